// What the viewer shows, as core computed it (how the user asked to see it: view_state.h).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "shr/data/corrections.h"
#include "shr/data/sample.h"
#include "shr/evaluation/evaluation.h"
#include "shr/model/face_model.h"
#include "shr/model/projected_model.h"
#include "shr/registration/alignment_score.h"
#include "shr/registration/hypothesis.h"
#include "shr/registration/move_alternatives.h"
#include "shr/registration/registration_setup.h"
#include "shr/registration/sensible_points.h"
#include "shr/registration/state_descriptor.h"
#include "shr/registration/trace.h"
#include "shr/registration/visibility.h"

namespace shr::ui {

// The sample's own model at its true pose (core's projection, contour marched): the truth's
// mesh, drawn apart from the registered one.
struct MeshOverlay {
  std::string model_name;
  int vertex_count = 0;
  Eigen::Matrix3Xf shape;  // the true shape (identity, expression), model space
  Eigen::Matrix3Xi triangles;
  WeakPerspective pose;    // the true pose
  ProjectedModel projected;
};

// SHR run on the sample by core, to be replayed move by move.
struct Registration {
  Trace trace;
  // The model (owned by the sample source) and the registered shape.
  std::optional<RegistrationModel> registered;
  RefinementParams params;           // what it was registered with
  float step = 0;                    // ε2 · ω: a move's length, image pixels
  ScoreMaps maps;                    // what the score and τ sample (blurred H_a, H_b^Σ)
  float fp_max = 1, nfp_max = 1;     // their largest values: the samples' colour scales
  const VisibilityModel* visibility = nullptr;  // the one it used (kept by the set-up)
  bool had_references = false;                   // SPs could start by retrieval
  Evaluation figures;  // against the ground truth (evaluation.h): NRME per move, ...
};

// One frame's content.
struct Scene {
  Sample sample;
  std::optional<MeshOverlay> mesh;  // the model at the true pose
  std::optional<Registration> registration;
  std::string source;  // where the sample came from, for the panel
  std::string entry;   // the file it was read from (a correction writes it); empty: generated
  std::string note;    // why there is no mesh or registration, when there is none
  bool no_face_found = false;  // a photo the face detector found no face in (NoFaceFound)
};

// The set-up of the shipped models (default settings, every policy), loaded once for the
// process: every sample source and the dataset table's workers share it.
std::shared_ptr<const RegistrationSetup> shipped_setup();

// What the viewer registers with: core's set-up (shared with the dataset table's worker) and
// the policy the user chose.
struct Engine {
  std::shared_ptr<const RegistrationSetup> setup = shipped_setup();
  PolicyKind policy = PolicyKind::Network;
};

// Registers `model` (when given) to the sample with SHR when it has maps, and projects
// `true_model` (when given: the model the sample's truth is a shape of) at the true pose when
// it has one; a note says why there is no registration or true mesh.
Scene make_scene(Sample sample, const FaceModel* model, const FaceModel* true_model,
                 const Engine& engine);

// The hypotheses before the moves, as move numbers: the paper's baselines (P from all the
// detected FPs, from the visible ones) and SHR's initial hypothesis; 0..n-1 are the moves.
inline constexpr int kMoveFpAll = -3, kMoveFpVis = -2, kMoveInitial = -1;
// The reference hypothesis of move kMoveFpAll..kMoveInitial, its figures, and its name.
const ScoredPose& reference_hypothesis(const Trace& trace, int move);
const HypothesisFigures& reference_figures(const Evaluation& figures, int move);
const char* reference_name(int move);

// What the viewer draws of one hypothesis (a reference one or a move; a baseline that could
// not be fitted shows the initial hypothesis). Baselines have no SPs.
struct HypothesisOverlay {
  WeakPerspective pose;      // the move's P_h
  ProjectedModel projected;  // the mesh at the move's pose
  Eigen::Matrix2Xf sps;      // the SPs after the move
  Eigen::Matrix2Xf sp_path;  // the moved SP's positions after each move of its run so far
  Eigen::Matrix2Xf initial_sps;  // where the SPs started (x_c^0); empty for the baselines
  AlignmentScore score;
  bool valid = true;         // false: a what-if with too few points to fit a pose, or a skipped move
  std::optional<float> nrme;  // a what-if's, with a true pose (a move's is Registration's)
  // What the hypothesis's τ and s3 sample (core's), with the visibility decisions used.
  StateSamples state;
  std::array<LineSamples, 2> lines;  // Θ1 (contour), Θ2 (nose ridge)
  Eigen::Matrix2Xf patterns;         // each FP's 14x14 map-pixel neighbourhood, 4 corners each
  std::array<bool, kNumFPs> visible{};
  float fp_max = 1, nfp_max = 1;     // the samples' colour scales (Registration's)
  // A move's explanation (moves only): which SP moved and from where, and the hypothesis
  // before it with the four moves that SP could have made from it (core's, as greedy sees it).
  struct MoveExplanation {
    int sp = 0;
    Eigen::Vector2f from = Eigen::Vector2f::Zero();
    Action chosen = Action::Up;
    MoveAlternatives alternatives;
  };
  std::optional<MoveExplanation> move;
};
HypothesisOverlay hypothesis_at(const Registration& r, int move);

// A what-if: the SPs moved by hand and the visibility decisions flipped by hand, started from
// a hypothesis of the trace; core fits, projects and scores it as the refinement would.
struct WhatIf {
  int from_move = kMoveInitial;  // the hypothesis it started from; showing another drops it
  Eigen::Matrix2Xf sps;          // 2 x N
  std::array<bool, kNumFPs> visible{};
};
WhatIf what_if_from(const Registration& r, int move);
// `sample` gives the NRME when it has a true pose.
HypothesisOverlay what_if_at(const Registration& r, const Sample& sample, const WhatIf& w);

// A landmark of the shown hypothesis, for inspection (its samples and bits).
using LandmarkRef = LandmarkId;  // corrections.h
std::string landmark_label(const LandmarkRef& l);  // "FP 13 nose_tip"
std::string landmark_name(const LandmarkRef& l);   // "fp:13", as the command line takes it
std::optional<LandmarkRef> landmark_from_name(const std::string& name);
// The landmark of `h` nearest `image_point`, when one is within `radius` image pixels.
std::optional<LandmarkRef> nearest_landmark(const HypothesisOverlay& h,
                                            const Eigen::Vector2f& image_point, float radius);
// Likewise among any FPs (2 x 19) and NFPs (2 x 21): the ground truth's, for corrections.
std::optional<LandmarkRef> nearest_landmark(const Eigen::Matrix2Xf& fps, const Eigen::Matrix2Xf& nfps,
                                            const Eigen::Vector2f& image_point, float radius);
// The SP of `h` nearest `image_point` within `radius`, or -1.
int nearest_sp(const HypothesisOverlay& h, const Eigen::Vector2f& image_point, float radius);

// Which confidence map the map layer shows.
enum class MapLayer { None, Fp, Nfp, FpMax, NfpMax, NfpSum };
const char* map_layer_name(MapLayer layer);
std::optional<MapLayer> map_layer_from_name(const std::string& name);

// The map a layer shows (empty when the sample has no such maps), and its transform.
struct MapView {
  cv::Mat values;  // CV_32F
  Eigen::Matrix<float, 2, 3> map_to_image = Eigen::Matrix<float, 2, 3>::Identity();
  std::string label;
};
// `blurred`: the maps as the score and τ sample them (the registration's blurred H_a and
// H_b^Σ; the score never blurs single NFP maps, so those layers stay as detected).
MapView select_map(const Scene& scene, MapLayer layer, int index, bool blurred = false);

}  // namespace shr::ui
