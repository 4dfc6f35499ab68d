// The interactive viewer: a GLFW window (OpenGL 3.3 core) drawing the same Studio frame as
// the headless path, with keyboard and mouse control.
#pragma once

#include "shr/ui/sample_source.h"
#include "shr/ui/scene.h"

namespace shr::ui {

// Runs until the window is closed or Esc is pressed. Throws std::runtime_error when no
// window can be opened (no display, no OpenGL 3.3).
void run_window(SampleSource& source, const ViewState& view, int width, int height);

}  // namespace shr::ui
