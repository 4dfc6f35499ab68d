// The viewer's frame rendered with no display at all: EGL, an offscreen framebuffer, the
// same Studio frame as the window, read back to an image.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "shr/ui/sample_source.h"
#include "shr/ui/scene.h"

namespace shr::ui {

struct HeadlessFrame {
  cv::Mat image;      // CV_8UC3 RGB, top row first
  std::string error;  // what the viewer reported (a sample that did not load), if anything
};

// Throws std::runtime_error when no headless OpenGL is available or the size is not positive.
HeadlessFrame render_headless(SampleSource& source, const ViewState& view, int width, int height);

}  // namespace shr::ui
