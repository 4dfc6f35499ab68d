// What the viewer shows, as core computed it, and how the user asked to see it.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>

#include "shr/projected_model.h"
#include "shr/rendered_sample.h"

namespace shr::ui {

// One frame's content: the sample image and the model projected over it.
struct Scene {
  std::string model_name;
  int vertex_count = 0;
  cv::Mat image;  // CV_8UC3, RGB
  Eigen::Matrix3Xi triangles;
  ProjectedModel projected;
  SamplePose pose;  // the pose the image was rendered at
};

// Asks core for everything the viewer shows of `model` rendered at `pose`.
Scene make_scene(const FaceModel& model, const SamplePose& pose);

// Display choices; changing them never changes what core computed.
struct ViewState {
  bool show_panels = true;
  bool show_image = true;
  bool show_mesh = true;
  bool show_fps = true;
  bool show_nfps = true;
  float image_opacity = 1.0f;
  float mesh_opacity = 0.35f;
  float marker_size = 9.0f;  // diameter, framebuffer pixels
  float zoom = 1.0f;         // 1 fits the image in the view
  Eigen::Vector2f pan = Eigen::Vector2f::Zero();  // framebuffer pixels
  // Set by the panels when the user edits the pose; the owner recomputes the scene.
  bool pose_edited = false;
  SamplePose requested_pose;
  std::string error;  // the last thing that failed, shown in the panel; the viewer goes on
};

// The area of the framebuffer the image is drawn in: what the panels leave free.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;  // framebuffer pixels, y down
};

inline constexpr int kPanelWidth = 320;

Viewport image_viewport(const ViewState& view, int framebuffer_width, int framebuffer_height);

// Image pixel -> framebuffer pixel (homogeneous 2D): the image fitted into the viewport,
// centred, then zoomed about the viewport centre and panned.
Eigen::Matrix3f image_to_framebuffer(const cv::Size& image, const ViewState& view,
                                     int framebuffer_width, int framebuffer_height);

}  // namespace shr::ui
