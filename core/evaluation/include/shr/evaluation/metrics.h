// Errors against ground truth, normalised by ω (the square root of the face ROI's area).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "shr/data/sample.h"
#include "shr/registration/hypothesis.h"

namespace shr {

// Mean point-to-point distance over ω (NME).
float nme(const Eigen::Matrix2Xf& predicted, const Eigen::Matrix2Xf& truth, float omega);

// The paper's NRME: the mean distance between the 38 projected model landmarks (19 FPs and
// 21 NFPs, the chin and nose tip counted once) and their ground truth, over ω.
float nrme(const RegistrationModel& model, const WeakPerspective& pose, const GroundTruth& truth,
           float omega);

// Each point's distance to its truth over ω.
Eigen::VectorXf point_errors(const Eigen::Matrix2Xf& predicted, const Eigen::Matrix2Xf& truth,
                             float omega);

// The paper's Table 2 landmarks, FP-net+SHR: FP-net's detections where an FP is judged
// visible, the registered model's projection (2 x 19) where it is judged occluded.
Eigen::Matrix2Xf shr_landmarks(const Eigen::Matrix2Xf& detected,
                               const std::array<bool, kNumFPs>& visible,
                               const Eigen::Matrix2Xf& projected);

// The paper's Table 2 failure threshold on a face's NME, and the rule: a face fails above it.
inline constexpr float kFailureNme = 0.04f;
inline bool landmark_failure(float nme, float threshold = kFailureNme) { return nme > threshold; }

// The fraction of errors above a threshold (a failure rate).
float failure_rate(const std::vector<float>& errors, float threshold);

}  // namespace shr
