// The weak-perspective camera of the paper: x = P [y; 1], P = [s R_{1,2} | t], mapping model
// millimetres to image pixels (origin at the top-left pixel's centre, x right, y down).
//
// Angles, in degrees, with R = Rz(roll) Rx(pitch) Ry(yaw) applied to model points (x to the
// subject's left, y up, z out of the face):
//   yaw   > 0: the face turns towards the image's right (the subject's left),
//   pitch > 0: the face looks down,
//   roll  > 0: the face tilts counter-clockwise in the image.
// The image's y axis points down, so P's second row is -s times R's second row.
#pragma once

#include <Eigen/Core>
#include <stdexcept>

namespace shr {

struct WeakPerspective {
  float scale = 1.0f;  // pixels per millimetre
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector2f translation = Eigen::Vector2f::Zero();  // pixels

  static WeakPerspective from_angles(float scale, float yaw_deg, float pitch_deg, float roll_deg,
                                     const Eigen::Vector2f& translation);

  // The 2x4 matrix P.
  Eigen::Matrix<float, 2, 4> matrix() const;

  // 2 x N image points of 3 x N model points.
  Eigen::Matrix2Xf project(const Eigen::Matrix3Xf& points) const;

  // Camera-space depth of each point (larger is nearer the camera), for z-buffering.
  Eigen::RowVectorXf depth(const Eigen::Matrix3Xf& points) const;

  // The rotation as yaw, pitch, roll in degrees (from_angles' inverse; pitch in [-90, 90]).
  Eigen::Vector3f angles() const;
};

// Enough points, but in a configuration that determines no camera: a caller may skip such a
// fit where too few points would be an error.
struct DegenerateFit : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The weak-perspective camera that best maps 3D points `model` (3 x N) onto image points
// `image` (2 x N): the affine least-squares fit of P, then the nearest scaled rotation (by
// SVD, determinant fixed to +1), optionally weighted per point (weights >= 0).
// Throws std::invalid_argument for fewer than 4 points (of positive weight), mismatched
// sizes or non-finite input, and DegenerateFit for a degenerate configuration (points nearly
// coplanar or collinear in 3D, or all at one image point).
WeakPerspective fit_weak_perspective(const Eigen::Matrix2Xf& image, const Eigen::Matrix3Xf& model,
                                     const Eigen::VectorXf& weights = {});

}  // namespace shr
