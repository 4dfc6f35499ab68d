// The interactive viewer: a GLFW window (OpenGL 3.3 core) drawing the same frame as the
// headless path, with keyboard and mouse control.
#pragma once

#include <functional>

#include "shr/ui/scene.h"

namespace shr::ui {

// Asks core for the scene at a new pose (the viewer never projects anything itself).
using SceneBuilder = std::function<Scene(const SamplePose&)>;

// Runs until the window is closed or Esc is pressed. Throws std::runtime_error when no
// window can be opened (no display, no OpenGL 3.3).
void run_window(Scene scene, ViewState view, const SceneBuilder& rebuild, int width,
                int height);

}  // namespace shr::ui
