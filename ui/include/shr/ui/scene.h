// What the viewer shows, as core computed it, and how the user asked to see it.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "shr/evaluation/evaluation.h"
#include "shr/registration/alignment_score.h"
#include "shr/model/face_model.h"
#include "shr/registration/hypothesis.h"
#include "shr/registration/registration_setup.h"
#include "shr/model/projected_model.h"
#include "shr/data/sample.h"
#include "shr/registration/sensible_points.h"
#include "shr/registration/state_descriptor.h"
#include "shr/registration/trace.h"
#include "shr/registration/visibility.h"

namespace shr::ui {

// The sample's model projected at its true pose (core's projection, contour marched).
struct MeshOverlay {
  std::string model_name;
  int vertex_count = 0;
  Eigen::Matrix3Xi triangles;
  float front_winding = 1.0f;  // wireframe.h
  ProjectedModel projected;
};

// SHR run on the sample by core, to be replayed move by move.
struct Registration {
  Trace trace;
  // The model (owned by the sample source) and the registered shape.
  std::optional<RegistrationModel> registered;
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
  std::string note;    // why there is no mesh or registration, when there is none
};

// What the viewer registers with: core's set-up (shared with the dataset table's worker) and
// the policy the user chose.
struct Engine {
  std::shared_ptr<const RegistrationSetup> setup = std::make_shared<const RegistrationSetup>();
  PolicyKind policy = PolicyKind::Network;
};

// Projects `model` (when given and the sample has a true pose and shape) over the sample and,
// when the sample has maps, registers it with SHR (a note says why not when that fails).
Scene make_scene(Sample sample, const FaceModel* model, const Engine& engine);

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
  bool valid = true;         // false: a what-if with too few points to fit a pose
  std::optional<float> nrme;  // a what-if's, with a true pose (a move's is Registration's)
  // What the hypothesis's τ and s3 sample (core's), with the visibility decisions used.
  StateSamples state;
  std::array<LineSamples, 2> lines;  // Θ1 (contour), Θ2 (nose ridge)
  Eigen::Matrix2Xf patterns;         // each FP's 14x14 map-pixel neighbourhood, 4 corners each
  std::array<bool, kNumFPs> visible{};
  float fp_max = 1, nfp_max = 1;     // the samples' colour scales (Registration's)
};
HypothesisOverlay hypothesis_at(const Registration& r, int move);

// The registered shape shaded at `pose` by core's renderer in a clay tint (not skin, so that
// it stands out from the photo), as RGBA of the image's `size`: transparent off the face.
cv::Mat shaded_mesh(const Registration& r, const WeakPerspective& pose, const cv::Size& size);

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
struct LandmarkRef {
  bool fp = true;  // else an NFP
  int index = 0;
  bool operator==(const LandmarkRef& o) const { return fp == o.fp && index == o.index; }
};
std::string landmark_label(const LandmarkRef& l);  // "FP 13 nose_tip"
std::string landmark_name(const LandmarkRef& l);   // "fp:13", as the command line takes it
std::optional<LandmarkRef> landmark_from_name(const std::string& name);
// The landmark of `h` nearest `image_point`, when one is within `radius` image pixels.
std::optional<LandmarkRef> nearest_landmark(const HypothesisOverlay& h,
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

enum class Command;       // commands.h
enum class ReviewMetric;  // review.h

// Display choices; changing them never changes what core computed.
struct ViewState {
  bool show_panels = true;
  bool show_help = false;  // the key overlay
  bool show_image = true;
  bool show_mesh = true;
  bool show_shaded = false;  // the hypothesis's mesh shaded (core's renderer), under the wireframe
  bool show_landmarks = true;
  bool show_occluders = true;
  bool show_descriptors = false;      // τ's samples: FP patterns, NFP normal samples
  bool show_sampling_lines = false;   // Θ1, Θ2 and s3's samples along them
  bool show_retrieval = false;        // the retrieved reference shapes and their median
  std::optional<LandmarkRef> inspect;  // the landmark whose samples the panel lists
  std::optional<LandmarkRef> hover;    // the landmark under the cursor (the window only)
  MapLayer map_layer = MapLayer::None;
  int map_index = 0;
  bool map_blurred = false;  // the blurred maps the score samples, where there are such
  float image_opacity = 1.0f;
  float mesh_opacity = 0.3f;
  float shaded_opacity = 0.6f;
  float map_opacity = 0.85f;
  float marker_size = 9.0f;                       // diameter, framebuffer pixels
  float zoom = 1.0f;                              // 1 fits the image in the view
  Eigen::Vector2f pan = Eigen::Vector2f::Zero();  // framebuffer pixels
  // Requests from the panels and keys, served by the owner of the sample source.
  int sample_index = 0;
  bool reload = false;
  int move = kMoveInitial;  // the hypothesis shown: a reference one (< 0) or a move
  bool show_hypothesis = true;
  std::optional<WhatIf> what_if;  // replaces the shown move's hypothesis; a move clears it
  PolicyKind policy = PolicyKind::Network;  // a change re-registers the sample
  bool playing = false;     // stepping through the moves by itself (the window only)
  float play_speed = 30.0f;  // moves per second
  double play_clock = 0;     // seconds of play not yet turned into moves
  bool show_review = false;  // the dataset table
  ReviewMetric review_metric{};  // what a failure is judged by (review.h; NRME of SHR)
  float review_threshold = 0.02f;
  std::optional<Command> review_request;  // a review command for the review's owner
  std::string error;   // the last thing that failed, shown in the panel; the viewer goes on
  std::string status;  // the last thing done that has no picture (a saved session), likewise
};

// The area of the framebuffer the image is drawn in: what the panels leave free.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;  // framebuffer pixels, y down
};

inline constexpr int kPanelWidth = 340;

Viewport image_viewport(const ViewState& view, int framebuffer_width, int framebuffer_height);

// Image pixel -> framebuffer pixel (homogeneous 2D): the image fitted into the viewport,
// centred, then zoomed about the viewport centre and panned.
Eigen::Matrix3f image_to_framebuffer(const cv::Size& image, const ViewState& view,
                                     int framebuffer_width, int framebuffer_height);

}  // namespace shr::ui
