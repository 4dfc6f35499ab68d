#include "shr/ui/headless.h"

#include <imgui.h>

#include <chrono>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "shr/ui/commands.h"
#include "shr/ui/egl_context.h"
#include "shr/ui/gl.h"
#include "shr/ui/imgui_setup.h"
#include "shr/ui/review.h"
#include "shr/ui/studio.h"

namespace shr::ui {

namespace {

// An RGBA8 framebuffer object of the given size, bound while it lives.
class OffscreenTarget {
 public:
  OffscreenTarget(int width, int height) {
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("headless OpenGL: a " + std::to_string(width) + "x" +
                               std::to_string(height) + " framebuffer is not supported");
    }
  }
  ~OffscreenTarget() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteRenderbuffers(1, &color_);
    glDeleteFramebuffers(1, &fbo_);
  }
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

 private:
  GLuint fbo_ = 0, color_ = 0;
};

constexpr int kMaxSide = 8192;

}  // namespace

struct HeadlessStudio::Parts {
  Parts(SampleSource& source, const ViewState& view, int width, int height)
      : target(width, height), studio(source, view) {
    ImGui::GetIO().DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
  }
  // In the order they are made, and the reverse of that in which they go.
  EglContext context;
  OffscreenTarget target;
  ImGuiSession imgui;
  Studio studio;
};

HeadlessStudio::HeadlessStudio(SampleSource& source, const ViewState& view, int width, int height)
    : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    throw std::runtime_error("render size must be between 1 and " + std::to_string(kMaxSide) +
                             " pixels a side, not " + std::to_string(width) + "x" +
                             std::to_string(height));
  }
  parts_ = std::make_unique<Parts>(source, view, width, height);
}

HeadlessStudio::~HeadlessStudio() = default;

Studio& HeadlessStudio::studio() { return parts_->studio; }

void HeadlessStudio::frame() {
  parts_->studio.frame(width_, height_);
  glFinish();
}

cv::Mat HeadlessStudio::read() const {
  cv::Mat rgba(height_, width_, CV_8UC4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
  cv::Mat rgb;
  cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
  cv::flip(rgb, rgb, 0);  // GL's first row is the bottom one
  return rgb;
}

HeadlessFrame render_headless(SampleSource& source, const ViewState& view, int width, int height,
                              int timed_frames) {
  // The table shows every sample's row, as the window does once its review has finished.
  if (view.review.table && source.review()) source.review()->wait();
  HeadlessStudio headless(source, view, width, height);
  Studio& studio = headless.studio();
  // ImGui lays a window out from the previous frame's sizes: the second frame is the one a
  // window settled into, as a person would see it.
  for (int frame = 0; frame < 2; ++frame) headless.frame();
  double frame_ms = 0;
  if (timed_frames > 0) {
    const auto start = std::chrono::steady_clock::now();
    for (int frame = 0; frame < timed_frames; ++frame) {
      // Playing, each timed frame shows the next move: the cost of a changing hypothesis.
      advance_playback(studio.view(), studio.scene(), 1.0 / studio.view().playback.speed);
      headless.frame();
    }
    frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                   .count() /
               timed_frames;
  }
  return {headless.read(), studio.view().messages.error, frame_ms, studio.request_error()};
}

}  // namespace shr::ui
