#include "shr/model/yaw_limit.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "shr/model/software_renderer.h"

namespace shr {

namespace {

// Visible projected area of the triangles by the sign of their winding in the image.
struct SignedAreas {
  float positive = 0, negative = 0;
};

SignedAreas visible_areas(const FaceModel& model, float yaw_deg, float pitch_deg, int image) {
  const Eigen::Matrix3Xf& v = model.mean;
  WeakPerspective pose =
      WeakPerspective::from_angles(1.0f, yaw_deg, pitch_deg, 0, Eigen::Vector2f::Zero());
  // Framed as a sample frames it: the face, its FPs' box doubled (about a 300-W crop), so that
  // what a head model shows below its neck or behind its ears is not counted; without FPs,
  // the whole mesh with a margin.
  const bool has_fps = !model.landmarks.fp[0].empty();
  const Eigen::Matrix2Xf unit = pose.project(has_fps ? model.fp_points(v) : v);
  const Eigen::Vector2f lo = unit.rowwise().minCoeff(), hi = unit.rowwise().maxCoeff();
  const float margin = has_fps ? 2.0f : 1.0f / 0.9f;
  pose.scale = static_cast<float>(image) / (margin * std::max((hi - lo).maxCoeff(), 1e-6f));
  pose.translation = Eigen::Vector2f::Constant(0.5f * (image - 1)) - 0.5f * pose.scale * (lo + hi);
  RenderOptions options;
  options.size = {image, image};
  const RenderedFace render = render_face(v, model.triangles, std::nullopt, pose, options);
  const Eigen::Matrix2Xf xy = pose.project(v);
  const Eigen::RowVectorXf z = pose.depth(v);
  SignedAreas areas;
  for (Eigen::Index t = 0; t < model.triangles.cols(); ++t) {
    const Eigen::Vector2f a = xy.col(model.triangles(0, t)), b = xy.col(model.triangles(1, t)),
                          c = xy.col(model.triangles(2, t));
    const float area = 0.5f * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    const float depth =
        (z(model.triangles(0, t)) + z(model.triangles(1, t)) + z(model.triangles(2, t))) / 3;
    if (!render.visible((a + b + c) / 3, depth, 0.5f)) continue;
    (area > 0 ? areas.positive : areas.negative) += std::abs(area);
  }
  return areas;
}

// Sources wind their triangles either way: the outside is the winding a frontal view shows most.
bool outside_positive(const FaceModel& model, int image) {
  const SignedAreas frontal = visible_areas(model, 0, 0, image);
  return frontal.positive >= frontal.negative;
}

float inside_fraction(const FaceModel& model, float yaw_deg, float pitch_deg, int image,
                      bool positive_outside) {
  const SignedAreas turned = visible_areas(model, yaw_deg, pitch_deg, image);
  const float total = turned.positive + turned.negative;
  const float outside = positive_outside ? turned.positive : turned.negative;
  return total > 0 ? 1.0f - outside / total : 0.0f;
}

}  // namespace

float inside_fraction(const FaceModel& model, float yaw_deg, float pitch_deg, int image) {
  return inside_fraction(model, yaw_deg, pitch_deg, image, outside_positive(model, image));
}

float yaw_limit(const FaceModel& model, float pitch_max, const YawLimitSettings& s) {
  const bool positive = outside_positive(model, s.image);
  // Turned either way, looked at from level, from above and from below (the rim of a mask
  // shows its inside soonest with the face tipped), against what the face shows of its inside
  // turned to the front (a mouth, nostrils, eye sockets).
  const std::array<float, 3> pitches{0.0f, pitch_max, -pitch_max};
  std::array<float, 3> frontal;
  for (size_t p = 0; p < pitches.size(); ++p)
    frontal[p] = inside_fraction(model, 0, pitches[p], s.image, positive);
  const auto shows_inside = [&](float yaw) {
    for (float y : {yaw, -yaw})
      for (size_t p = 0; p < pitches.size(); ++p)
        if (inside_fraction(model, y, pitches[p], s.image, positive) - frontal[p] > s.inside_fraction)
          return true;
    return false;
  };
  const int steps = static_cast<int>(std::floor(s.max / s.step + 1e-4f));
  for (int k = 1; k <= steps; ++k)
    if (shows_inside(s.step * static_cast<float>(k))) return s.step * static_cast<float>(k - 1);
  return s.step * static_cast<float>(steps);
}

}  // namespace shr
