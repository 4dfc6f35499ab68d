// A z-buffered, shaded rendering of a face mesh under a weak-perspective camera, on the CPU
// (core has no GL). Its images are what synthetic samples show; its depth buffer decides the
// self-occlusion of landmarks.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

#include "shr/model/weak_perspective.h"

namespace shr {

struct RenderedFace {
  cv::Mat image;  // CV_8UC3, RGB
  cv::Mat depth;  // CV_32F, camera depth in pixels (larger is nearer); -inf where empty

  // Whether a point at image position p and depth d is in front of (or on) the rendered
  // surface, within `tolerance` pixels of depth. Points outside the image are not visible.
  bool visible(const Eigen::Vector2f& p, float d, float tolerance) const;
};

// Area-weighted vertex normals of `camera` (3 x N, camera space: the pose's rotation applied),
// unit length; the viewer's OpenGL shading lights them as render_face does.
Eigen::Matrix3Xf camera_normals(const Eigen::Matrix3Xf& camera, const Eigen::Matrix3Xi& triangles);

struct RenderOptions {
  cv::Size size{640, 480};
  cv::Vec3b background_top{54, 60, 72};  // RGB, a vertical gradient behind the face
  cv::Vec3b background_bottom{22, 24, 30};
  cv::Mat background;  // CV_8UC3 RGB of `size`: drawn instead of the gradient when given
  Eigen::Vector3f albedo{0.86f, 0.68f, 0.58f};  // skin, used when the model has no colour
  Eigen::Vector3f light{-0.35f, 0.45f, 1.0f};   // camera space, towards the light
  float ambient = 0.28f;
};

// Renders the triangles of `vertices` (3 x N, model space) seen through `pose`, Gouraud
// shaded with Lambert lighting lit from both sides (winding varies between sources).
RenderedFace render_face(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xi& triangles,
                         const std::optional<Eigen::Matrix3Xf>& color, const WeakPerspective& pose,
                         const RenderOptions& options = {});

}  // namespace shr
