#include "shr/ui/view_state.h"

#include <algorithm>

namespace shr::ui {

Viewport image_viewport(const ViewState& view, int framebuffer_width, int framebuffer_height) {
  const int left = view.layers.panels ? std::min(kPanelWidth, framebuffer_width / 2) : 0;
  return {left, 0, std::max(1, framebuffer_width - left), std::max(1, framebuffer_height)};
}

Eigen::Matrix3f image_to_framebuffer(const cv::Size& image, const ViewState& view,
                                     int framebuffer_width, int framebuffer_height) {
  const Viewport vp = image_viewport(view, framebuffer_width, framebuffer_height);
  const float fit = std::min(static_cast<float>(vp.width) / std::max(image.width, 1),
                             static_cast<float>(vp.height) / std::max(image.height, 1));
  const float s = fit * view.camera.zoom;
  const Eigen::Vector2f image_centre(0.5f * (image.width - 1), 0.5f * (image.height - 1));
  const Eigen::Vector2f view_centre(vp.x + 0.5f * vp.width, vp.y + 0.5f * vp.height);
  const Eigen::Vector2f t = view_centre + view.camera.pan - s * image_centre;
  Eigen::Matrix3f m;
  m << s, 0, t.x(), 0, s, t.y(), 0, 0, 1;
  return m;
}

}  // namespace shr::ui
