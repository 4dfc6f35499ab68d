// The viewer's frame rendered with no display at all: EGL, an offscreen framebuffer, the
// same Studio frame as the window, read back to an image.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "shr/ui/sample_source.h"
#include "shr/ui/scene.h"
#include "shr/ui/view_state.h"

namespace shr::ui {

struct HeadlessFrame {
  cv::Mat image;        // CV_8UC3 RGB, top row first
  std::string error;    // what the viewer reported (a sample that did not load), if anything
  double frame_ms = 0;  // the mean time of the timed frames (finished with glFinish), if any
  std::string request_error;  // a --sample, --move or --map-index out of range (view_request.h)
};

class Studio;

// The viewer run headlessly frame by frame, as the window runs it: an EGL context, an
// offscreen framebuffer of the size, ImGui, and the Studio over `source`. Tests drive it
// with the requests the window sends (studio().corrections(), studio().view()), then frame().
// Throws std::runtime_error when no headless OpenGL is available or the size is not positive.
class HeadlessStudio {
 public:
  HeadlessStudio(SampleSource& source, const ViewState& view, int width, int height);
  ~HeadlessStudio();
  HeadlessStudio(const HeadlessStudio&) = delete;
  HeadlessStudio& operator=(const HeadlessStudio&) = delete;

  void frame();         // one frame into the offscreen framebuffer, finished (glFinish)
  cv::Mat read() const;  // the framebuffer, CV_8UC3 RGB, top row first
  Studio& studio();

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
  int width_, height_;
};

// Renders the view (two frames: ImGui settles its layout in the first), then `timed_frames`
// more to measure the frame time (with view.playback.playing, one move further each). Throws
// std::runtime_error when no headless OpenGL is available or the size is not positive.
HeadlessFrame render_headless(SampleSource& source, const ViewState& view, int width, int height,
                              int timed_frames = 0);

}  // namespace shr::ui
