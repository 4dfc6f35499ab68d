#include "shr/evaluation/metrics.h"

#include <algorithm>
#include <stdexcept>

namespace shr {

float nme(const Eigen::Matrix2Xf& predicted, const Eigen::Matrix2Xf& truth, float omega) {
  if (predicted.cols() != truth.cols() || truth.cols() == 0 || !(omega > 0)) {
    throw std::invalid_argument("NME: point counts differ, are zero, or ω is not positive");
  }
  return (predicted - truth).colwise().norm().mean() / omega;
}

float nrme(const RegistrationModel& model, const WeakPerspective& pose, const GroundTruth& truth,
           float omega) {
  const Hypothesis h = project_hypothesis(model, pose);
  // All 19 FPs, and the NFPs but the chin (NFP 8) and the nose tip (NFP 20), which are FPs.
  Eigen::Matrix2Xf p(2, 38), t(2, 38);
  p << h.fps, h.nfps.leftCols(8), h.nfps.middleCols(9, 11);
  t << truth.fps, truth.nfps.leftCols(8), truth.nfps.middleCols(9, 11);
  return nme(p, t, omega);
}

Eigen::VectorXf point_errors(const Eigen::Matrix2Xf& predicted, const Eigen::Matrix2Xf& truth,
                             float omega) {
  nme(predicted, truth, omega);  // checks
  return (predicted - truth).colwise().norm().transpose() / omega;
}

Eigen::Matrix2Xf shr_landmarks(const Eigen::Matrix2Xf& detected,
                               const std::array<bool, kNumFPs>& visible,
                               const Eigen::Matrix2Xf& projected) {
  if (detected.cols() != kNumFPs || projected.cols() != kNumFPs)
    throw std::invalid_argument("FP-net+SHR landmarks need 19 detected and 19 projected FPs");
  Eigen::Matrix2Xf out = detected;
  for (int k = 0; k < kNumFPs; ++k)
    if (!visible[k]) out.col(k) = projected.col(k);
  return out;
}

float failure_rate(const std::vector<float>& errors, float threshold) {
  if (errors.empty()) return 0.0f;
  const auto failed =
      std::count_if(errors.begin(), errors.end(), [&](float e) { return landmark_failure(e, threshold); });
  return static_cast<float>(failed) / static_cast<float>(errors.size());
}

}  // namespace shr
