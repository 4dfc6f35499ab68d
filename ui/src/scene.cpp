#include "shr/ui/scene.h"

#include <algorithm>

namespace shr::ui {

Scene make_scene(const FaceModel& model, const SamplePose& pose) {
  const RenderedSample sample = render_sample(model, pose);
  Scene scene;
  scene.model_name = model.name;
  scene.vertex_count = model.vertex_count();
  scene.image = sample.render.image;
  scene.triangles = model.triangles;
  scene.projected = project_model(model, sample.vertices, sample.pose, &sample.render);
  scene.pose = pose;
  return scene;
}

Viewport image_viewport(const ViewState& view, int framebuffer_width, int framebuffer_height) {
  const int left = view.show_panels ? std::min(kPanelWidth, framebuffer_width / 2) : 0;
  return {left, 0, std::max(1, framebuffer_width - left), std::max(1, framebuffer_height)};
}

Eigen::Matrix3f image_to_framebuffer(const cv::Size& image, const ViewState& view,
                                     int framebuffer_width, int framebuffer_height) {
  const Viewport vp = image_viewport(view, framebuffer_width, framebuffer_height);
  const float fit = std::min(static_cast<float>(vp.width) / std::max(image.width, 1),
                             static_cast<float>(vp.height) / std::max(image.height, 1));
  const float s = fit * view.zoom;
  const Eigen::Vector2f image_centre(0.5f * (image.width - 1), 0.5f * (image.height - 1));
  const Eigen::Vector2f view_centre(vp.x + 0.5f * vp.width, vp.y + 0.5f * vp.height);
  const Eigen::Vector2f t = view_centre + view.pan - s * image_centre;
  Eigen::Matrix3f m;
  m << s, 0, t.x(), 0, s, t.y(), 0, 0, 1;
  return m;
}

}  // namespace shr::ui
