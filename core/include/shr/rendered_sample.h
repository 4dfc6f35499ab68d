// A face model rendered at a known pose: the viewer's built-in default sample, and the
// ground truth its overlays are checked against.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "shr/face_model.h"
#include "shr/software_renderer.h"
#include "shr/weak_perspective.h"

namespace shr {

struct SamplePose {
  // The default: clearly non-frontal (contour marching and self-occlusion both show), well
  // inside the paper's range (|yaw| <= 90, |pitch|, |roll| <= 30).
  float yaw = 35.0f, pitch = -8.0f, roll = 6.0f;  // degrees (weak_perspective.h)
  cv::Size size{640, 480};
  float face_fraction = 0.6f;  // the landmarks' bounding box height over the image height
};

struct RenderedSample {
  std::string name;
  WeakPerspective pose;       // the true pose
  Eigen::Matrix3Xf vertices;  // the true shape (the model's mean)
  RenderedFace render;        // image and depth
};

// The pose that shows `vertices` at the given angles, scaled so that the 68 iBUG points
// span `face_fraction` of the image height, centred on them.
WeakPerspective frame_face(const FaceModel& model, const Eigen::Matrix3Xf& vertices,
                           const SamplePose& pose);

// Throws std::invalid_argument for a non-positive size or non-finite angles.
RenderedSample render_sample(const FaceModel& model, const SamplePose& pose = {});

}  // namespace shr
