#include "shr/rendered_sample.h"

#include <cmath>
#include <stdexcept>

namespace shr {

WeakPerspective frame_face(const FaceModel& model, const Eigen::Matrix3Xf& vertices,
                           const SamplePose& pose) {
  Eigen::Matrix3Xf ibug(3, kNumIbug);
  for (int i = 0; i < kNumIbug; ++i) ibug.col(i) = vertices.col(model.landmarks.ibug68[i]);
  WeakPerspective p = WeakPerspective::from_angles(1.0f, pose.yaw, pose.pitch, pose.roll,
                                                   Eigen::Vector2f::Zero());
  const Eigen::Matrix2Xf unit = p.project(ibug);
  const Eigen::Vector2f lo = unit.rowwise().minCoeff(), hi = unit.rowwise().maxCoeff();
  p.scale = pose.face_fraction * static_cast<float>(pose.size.height) /
            std::max(hi.y() - lo.y(), 1e-6f);
  const Eigen::Vector2f centre(0.5f * (pose.size.width - 1), 0.5f * (pose.size.height - 1));
  p.translation = centre - p.scale * 0.5f * (lo + hi);
  return p;
}

RenderedSample render_sample(const FaceModel& model, const SamplePose& pose) {
  if (pose.size.width <= 0 || pose.size.height <= 0) {
    throw std::invalid_argument("sample size must be positive, not " +
                                std::to_string(pose.size.width) + "x" +
                                std::to_string(pose.size.height));
  }
  if (!std::isfinite(pose.yaw) || !std::isfinite(pose.pitch) || !std::isfinite(pose.roll) ||
      !(pose.face_fraction > 0)) {
    throw std::invalid_argument("sample pose has a non-finite angle or a non-positive scale");
  }
  RenderedSample s;
  s.name = model.name;
  s.vertices = model.mean;
  s.pose = frame_face(model, s.vertices, pose);
  RenderOptions options;
  options.size = pose.size;
  s.render = render_face(s.vertices, model.triangles, model.color, s.pose, options);
  return s;
}

}  // namespace shr
