// The viewer's frame rendered with no display at all: EGL, an offscreen framebuffer, the
// same render_frame as the window, read back to an image.
#pragma once

#include <opencv2/core.hpp>

#include "shr/ui/scene.h"

namespace shr::ui {

// Returns the frame as CV_8UC3 RGB, top row first. Throws std::runtime_error when no
// headless OpenGL is available or the size is not positive.
cv::Mat render_headless(const Scene& scene, ViewState view, int width, int height);

}  // namespace shr::ui
