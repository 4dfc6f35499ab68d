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

HeadlessFrame render_headless(SampleSource& source, const ViewState& view, int width, int height,
                              int timed_frames) {
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    throw std::runtime_error("render size must be between 1 and " + std::to_string(kMaxSide) +
                             " pixels a side, not " + std::to_string(width) + "x" +
                             std::to_string(height));
  }
  EglContext context;
  OffscreenTarget target(width, height);
  ImGuiSession imgui;
  ImGui::GetIO().DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
  // The table shows every sample's row, as the window does once its review has finished.
  if (view.review.table && source.review()) source.review()->wait();
  Studio studio(source, view);
  // ImGui lays a window out from the previous frame's sizes: the second frame is the one a
  // window settled into, as a person would see it.
  for (int frame = 0; frame < 2; ++frame) studio.frame(width, height);
  glFinish();
  double frame_ms = 0;
  if (timed_frames > 0) {
    const auto start = std::chrono::steady_clock::now();
    for (int frame = 0; frame < timed_frames; ++frame) {
      // Playing, each timed frame shows the next move: the cost of a changing hypothesis.
      advance_playback(studio.view(), studio.scene(), 1.0 / studio.view().playback.speed);
      studio.frame(width, height);
      glFinish();
    }
    frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                   .count() /
               timed_frames;
  }

  cv::Mat rgba(height, width, CV_8UC4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
  cv::Mat rgb;
  cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
  cv::flip(rgb, rgb, 0);  // GL's first row is the bottom one
  return {rgb, studio.view().messages.error, frame_ms, studio.request_error()};
}

}  // namespace shr::ui
