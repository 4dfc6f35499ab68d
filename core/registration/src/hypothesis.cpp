#include "shr/registration/hypothesis.h"

#include <algorithm>

#include "shr/model/contour.h"

namespace shr {

RegistrationModel::RegistrationModel(const FaceModel& m, Eigen::Matrix3Xf shape)
    : model(&m), vertices(std::move(shape)), fps(m.fp_points(vertices)) {}

void project_hypothesis(const RegistrationModel& m, const WeakPerspective& pose, Hypothesis& h) {
  h.pose = pose;
  const Eigen::Matrix<float, 2, 4> p = pose.matrix();
  h.fps.resize(2, kNumFPs);
  h.fps.noalias() = p.leftCols<3>() * m.fps;
  h.fps.colwise() += p.col(3);
  const std::array<int, kNumNFPs> chosen = march_contour(*m.model, m.vertices, pose);
  Eigen::Matrix<float, 3, kNumNFPs> nfp3;
  for (int i = 0; i < kNumNFPs; ++i) nfp3.col(i) = m.vertices.col(chosen[i]);
  h.nfps.resize(2, kNumNFPs);
  h.nfps.noalias() = p.leftCols<3>() * nfp3;
  h.nfps.colwise() += p.col(3);
}

Hypothesis project_hypothesis(const RegistrationModel& m, const WeakPerspective& pose) {
  Hypothesis h;
  project_hypothesis(m, pose, h);
  return h;
}

WeakPerspective fit_hypothesis(const RegistrationModel& m, const std::vector<int>& sp_fps,
                               const Eigen::Matrix2Xf& sp_positions, const Eigen::Matrix2Xf& fps,
                               const std::array<bool, kNumFPs>& visible) {
  Eigen::Matrix2Xf x(2, kNumFPs);
  Eigen::Matrix3Xf y(3, kNumFPs);
  int n = 0;
  for (size_t j = 0; j < sp_fps.size(); ++j) {
    x.col(n) = sp_positions.col(static_cast<Eigen::Index>(j));
    y.col(n++) = m.fps.col(sp_fps[j]);
  }
  for (int k = 0; k < kNumFPs; ++k) {
    if (!visible[k] || std::find(sp_fps.begin(), sp_fps.end(), k) != sp_fps.end()) continue;
    x.col(n) = fps.col(k);
    y.col(n++) = m.fps.col(k);
  }
  return fit_weak_perspective(x.leftCols(n), y.leftCols(n));
}

}  // namespace shr
