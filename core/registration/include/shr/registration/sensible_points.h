// SensiblePoints (Section 3.3): N points that stand in for FPs likely to be occluded, and
// their initialisation: by reprojection near frontal, by robust shape retrieval when the
// head is turned more than 30°.
//
// The default SPs are the outer eye corners and the chin (N = 3). The paper defines SPs as
// FPs more likely than the others to be occluded (by out-of-plane rotation, hair, masks,
// glasses). In the synthetic world (yaw up to ±90°, 0-25 % patches) the outer eye corners are
// hidden in 32-37 % of samples (22-23 % self-occluded), among the FPs most often hidden
// that also lie far apart; the chin completes a triangle spanning the face, so moving the
// three constrains the whole pose. Measured against 7 other triples (brow ends, nostrils,
// inner eye corners, mouth corners, with the mouth centre, chin or nose tip) on 150
// synthetic samples at 9-25 % occlusion, it gave the lowest NRME after SHR (0.0126 against
// 0.0128-0.0140; FP(Vis) 0.0143).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "shr/data/confidence_maps.h"
#include "shr/data/sample.h"
#include "shr/registration/hypothesis.h"
#include "shr/registration/trace.h"

namespace shr {

inline const std::vector<int>& default_sp_fps() {
  static const std::vector<int> fps{6, 11, 18};  // r_eye_outer, l_eye_outer, chin
  return fps;
}

// A retrieval feature f_M: what describes a face for finding reference faces of a similar
// shape. Pluggable: the paper cuts it from an intermediate layer of FP-net.
using RetrievalFeature = std::function<Eigen::VectorXf(const Sample& sample)>;

// The default feature, until a CNN detector exists, is cut from the confidence maps: around
// each of the M = 3 FPs nearest the face's symmetry axis (nose tip, mouth centre, chin), at
// FP-net's prediction for it, a window of a quarter of the map's side (the paper's 1/4²
// response region) of the maximum of H_a and of H_b^Σ, averaged down to 5x5: 150 values.
// Throws std::invalid_argument for a sample without maps.
Eigen::VectorXf map_window_feature(const Sample& sample);

// The paper's feature: FP-net's intermediate layer (chosen by LDA, detector_training.h), as
// the network gave it for the sample's crop (Sample::fp_feature). Throws
// std::invalid_argument for a sample without one.
Eigen::VectorXf fp_net_feature(const Sample& sample);

// The features by the names reference databases record: "map-window", "fp-net". Throws
// std::invalid_argument for another name.
RetrievalFeature retrieval_feature(const std::string& name);

// Reference shapes for retrieval: a feature and the true 19 FPs of each reference sample.
struct ReferenceDatabase {
  std::string feature = "map-window";  // which RetrievalFeature made the features
  std::vector<Eigen::VectorXf> features;
  std::vector<Eigen::Matrix2Xf> shapes;
  int size() const { return static_cast<int>(shapes.size()); }
};

// From samples with maps and true FPs, with the feature of that name; throws
// std::invalid_argument when there are none, or as the feature does.
ReferenceDatabase build_reference_database(const std::vector<Sample>& samples,
                                           const std::string& feature = "map-window");
// With a feature of the caller's (recorded as "custom": such a database is not saved).
ReferenceDatabase build_reference_database(const std::vector<Sample>& samples,
                                           const RetrievalFeature& feature);
// Features are written to four decimals.
void save_reference_database(const ReferenceDatabase& db, const std::string& path);
// Throws std::runtime_error naming the file and what is wrong.
ReferenceDatabase load_reference_database(const std::string& path);

// The reference database the sample's maps' FP-net names ({"maps": {"references": PATH}} in
// its provenance, as for the visibility model), loaded once per path; null when none is named.
// Throws std::runtime_error when the named file does not load.
std::shared_ptr<const ReferenceDatabase> maps_reference_database(const Sample& sample);

inline constexpr int kRetrievedShapes = 5;     // the paper's 5 nearest
inline constexpr float kRetrievalYaw = 30.0f;  // retrieval beyond this |yaw|

struct SpInitInput {
  const RegistrationModel& model;
  const Eigen::Matrix2Xf& detected;  // x_a
  const std::array<bool, kNumFPs>& visible;
  const std::vector<int>& sp_fps;
  const Sample& sample;
  const ReferenceDatabase* references = nullptr;  // no retrieval without one
  float retrieval_yaw = kRetrievalYaw;
  RetrievalFeature feature = map_window_feature;  // the one the references were built with
};

// The head pose comes from x_v (all of x_a when fewer than 4 FPs are visible, or when they are
// degenerate: nearly coplanar or collinear in the model). Near frontal, or without
// references, the SPs are the pose's reprojection of their FPs; otherwise the 5 nearest
// reference shapes, each similarity-aligned to the visible FPs, give a median shape whose SP
// FPs are the SPs. Throws std::invalid_argument when not even x_a fits a pose.
SpInitialisation initialise_sps(const SpInitInput& in);

// The similarity transform (rotation, uniform scale, translation) taking `from` onto `to`
// (both 2 x N, N >= 2) in the least-squares sense, applied to `points`.
Eigen::Matrix2Xf align_similarity(const Eigen::Matrix2Xf& from, const Eigen::Matrix2Xf& to,
                                  const Eigen::Matrix2Xf& points);

}  // namespace shr
