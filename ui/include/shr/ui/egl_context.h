// A headless OpenGL 3.3 core context through EGL (Mesa's surfaceless platform): no X server,
// no window. Used by `shr-studio --render-to` and the image tests.
#pragma once

#include <EGL/egl.h>

namespace shr::ui {

class EglContext {
 public:
  // Creates the context and makes it current; throws std::runtime_error saying which EGL
  // step failed (and what to install) when there is no usable driver.
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace shr::ui
