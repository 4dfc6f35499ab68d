#include "shr/model/weak_perspective.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace shr {

WeakPerspective WeakPerspective::from_angles(float scale, float yaw_deg, float pitch_deg,
                                             float roll_deg, const Eigen::Vector2f& translation) {
  const float to_rad = static_cast<float>(M_PI) / 180.0f;
  WeakPerspective p;
  p.scale = scale;
  p.rotation = (Eigen::AngleAxisf(roll_deg * to_rad, Eigen::Vector3f::UnitZ()) *
                Eigen::AngleAxisf(pitch_deg * to_rad, Eigen::Vector3f::UnitX()) *
                Eigen::AngleAxisf(yaw_deg * to_rad, Eigen::Vector3f::UnitY()))
                   .toRotationMatrix();
  p.translation = translation;
  return p;
}

Eigen::Matrix<float, 2, 4> WeakPerspective::matrix() const {
  Eigen::Matrix<float, 2, 4> m;
  m.row(0) << scale * rotation.row(0), translation.x();
  m.row(1) << -scale * rotation.row(1), translation.y();
  return m;
}

Eigen::Matrix2Xf WeakPerspective::project(const Eigen::Matrix3Xf& points) const {
  const Eigen::Matrix<float, 2, 4> m = matrix();
  return (m.leftCols<3>() * points).colwise() + m.col(3);
}

Eigen::RowVectorXf WeakPerspective::depth(const Eigen::Matrix3Xf& points) const {
  return scale * rotation.row(2) * points;
}

Eigen::Vector3f WeakPerspective::angles() const {
  // R = Rz(roll) Rx(pitch) Ry(yaw): its third row is (-cos p sin y, sin p, cos p cos y) and
  // its middle column (-sin r cos p, cos r cos p, sin p).
  const Eigen::Matrix3f& r = rotation;
  const float to_deg = 180.0f / static_cast<float>(M_PI);
  const float pitch = std::asin(std::clamp(r(2, 1), -1.0f, 1.0f));
  const float yaw = std::atan2(-r(2, 0), r(2, 2));
  const float roll = std::atan2(-r(0, 1), r(1, 1));
  return {yaw * to_deg, pitch * to_deg, roll * to_deg};
}

WeakPerspective fit_weak_perspective(const Eigen::Matrix2Xf& image, const Eigen::Matrix3Xf& model,
                                     const Eigen::VectorXf& weights) {
  const Eigen::Index n = image.cols();
  if (model.cols() != n || (weights.size() != 0 && weights.size() != n)) {
    throw std::invalid_argument("weak-perspective fit: " + std::to_string(n) + " image points, " +
                                std::to_string(model.cols()) + " model points, " +
                                std::to_string(weights.size()) + " weights");
  }
  const Eigen::VectorXf w = weights.size() ? weights : Eigen::VectorXf::Ones(n);
  if (!image.allFinite() || !model.allFinite() || !w.allFinite() || (w.array() < 0).any()) {
    throw std::invalid_argument("weak-perspective fit: non-finite points or negative weights");
  }
  const int used = static_cast<int>((w.array() > 0).count());
  if (used < 4) {
    throw std::invalid_argument("weak-perspective fit: " + std::to_string(used) +
                                " points, at least 4 are needed");
  }
  const float total = w.sum();
  const Eigen::Vector2f x0 = image * w / total;
  const Eigen::Vector3f y0 = model * w / total;
  const Eigen::Matrix2Xf x = image.colwise() - x0;
  const Eigen::Matrix3Xf y = model.colwise() - y0;
  const Eigen::Matrix3f yy = y * w.asDiagonal() * y.transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3f> conditioning(yy);
  const Eigen::Vector3f sv = conditioning.singularValues();
  if (!(sv[2] > 1e-6f * sv[0])) {
    throw DegenerateFit(
        "weak-perspective fit: degenerate configuration (the model "
        "points are nearly coplanar or collinear)");
  }
  // The affine least-squares fit x = A y, then its nearest scaled rotation.
  const Eigen::Matrix<float, 2, 3> a = (x * w.asDiagonal() * y.transpose()) * yy.inverse();
  const Eigen::JacobiSVD<Eigen::Matrix<float, 2, 3>> svd(a,
                                                         Eigen::ComputeFullU | Eigen::ComputeFullV);
  const float scale = 0.5f * (svd.singularValues()[0] + svd.singularValues()[1]);
  if (!(scale > 0) || !std::isfinite(scale)) {
    throw DegenerateFit(
        "weak-perspective fit: degenerate configuration (all image "
        "points coincide)");
  }
  const Eigen::Matrix<float, 2, 3> rows =
      svd.matrixU() * Eigen::Matrix<float, 2, 3>::Identity() * svd.matrixV().transpose();
  WeakPerspective p;
  p.scale = scale;
  // P's second row is -s times R's second row (the image's y points down).
  p.rotation.row(0) = rows.row(0);
  p.rotation.row(1) = -rows.row(1);
  p.rotation.row(2) = p.rotation.row(0).cross(p.rotation.row(1));
  p.translation = x0 - p.matrix().leftCols<3>() * y0;
  return p;
}

}  // namespace shr
