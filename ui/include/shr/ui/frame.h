// One frame of the viewer, the same in the window and headless: clear, draw the scene,
// then the panels on top.
#pragma once

#include "shr/ui/overlay_renderer.h"
#include "shr/ui/scene.h"

namespace shr::ui {

inline constexpr float kClearColor[3] = {0.09f, 0.09f, 0.11f};

// Call after the platform backend's NewFrame (GLFW) or after setting io.DisplaySize
// (headless), with the OpenGL3 backend initialised.
void render_frame(const OverlayRenderer& renderer, const Scene& scene, ViewState& view,
                  int framebuffer_width, int framebuffer_height);

}  // namespace shr::ui
