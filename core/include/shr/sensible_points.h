// SensiblePoints (Section 3.3): N points that stand in for FPs likely to be occluded, and
// their initialisation: by reprojection near frontal, by robust shape retrieval when the
// head is turned more than 30°.
//
// The default SPs are the outer eye corners and the chin (N = 3). The paper defines SPs as
// FPs whose probability of being occluded (by out-of-plane rotation or by hair, masks,
// glasses) is higher than the others'; on the synthetic world at yaw up to ±90° the outer eye
// corners are the FPs most often self-occluded after the brow ends, and the chin is hidden
// by masks and hands; the three also span the face, so moving them constrains all of the
// pose (brow ends would leave the lower face to the other FPs).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "shr/confidence_maps.h"
#include "shr/hypothesis.h"
#include "shr/trace.h"

namespace shr {

inline const std::vector<int>& default_sp_fps() {
  static const std::vector<int> fps{6, 11, 18};  // r_eye_outer, l_eye_outer, chin
  return fps;
}

// The retrieval feature f_M. The paper cuts it from an intermediate layer of FP-net; until a
// CNN detector exists we cut it from the confidence maps themselves: around each of the
// M = 3 FPs nearest the face's symmetry axis (nose tip, mouth centre, chin), at FP-net's
// prediction for it, a window of a quarter of the map's side (the paper's 1/4² response
// region) of the maximum of H_a and of H_b^Σ, averaged down to 5x5: 150 values.
Eigen::VectorXf retrieval_feature(const ConfidenceMaps& fp_maps, const ConfidenceMaps& nfp_maps);

// Reference shapes for retrieval: a feature and the true 19 FPs of each reference sample.
struct ReferenceDatabase {
  std::vector<Eigen::VectorXf> features;
  std::vector<Eigen::Matrix2Xf> shapes;
  int size() const { return static_cast<int>(shapes.size()); }
};

// From samples with maps and true FPs; throws std::invalid_argument when there are none.
ReferenceDatabase build_reference_database(const std::vector<Sample>& samples);
void save_reference_database(const ReferenceDatabase& db, const std::string& path);
// Throws std::runtime_error naming the file and what is wrong.
ReferenceDatabase load_reference_database(const std::string& path);

inline constexpr int kRetrievedShapes = 5;          // the paper's 5 nearest
inline constexpr float kRetrievalYaw = 30.0f;       // retrieval beyond this |yaw|

struct SpInitInput {
  const RegistrationModel& model;
  const Eigen::Matrix2Xf& detected;             // x_a
  const std::array<bool, kNumFPs>& visible;
  const std::vector<int>& sp_fps;
  const ConfidenceMaps& fp_maps;
  const ConfidenceMaps& nfp_maps;
  const ReferenceDatabase* references = nullptr;  // no retrieval without one
  float retrieval_yaw = kRetrievalYaw;
};

// The head pose comes from x_v (all of x_a when fewer than 4 FPs are visible). Near frontal,
// or without references, the SPs are the pose's reprojection of their FPs; otherwise the 5
// nearest reference shapes, each similarity-aligned to the visible FPs, give a median shape
// whose SP FPs are the SPs. Throws std::invalid_argument when not even x_a fits a pose.
SpInitialisation initialise_sps(const SpInitInput& in);

// The similarity transform (rotation, uniform scale, translation) taking `from` onto `to`
// (both 2 x N, N >= 2) in the least-squares sense, applied to `points`.
Eigen::Matrix2Xf align_similarity(const Eigen::Matrix2Xf& from, const Eigen::Matrix2Xf& to,
                                  const Eigen::Matrix2Xf& points);

}  // namespace shr
