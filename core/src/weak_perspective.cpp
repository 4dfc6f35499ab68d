#include "shr/weak_perspective.h"

#include <Eigen/Geometry>
#include <cmath>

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

}  // namespace shr
