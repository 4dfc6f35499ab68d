#include "shr/ui/frame.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "shr/ui/panels.h"

namespace shr::ui {

void render_frame(const OverlayRenderer& renderer, const Scene& scene, ViewState& view,
                  int framebuffer_width, int framebuffer_height) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  if (view.show_panels) build_panels(scene, view, framebuffer_height);
  ImGui::Render();

  glViewport(0, 0, framebuffer_width, framebuffer_height);
  glClearColor(kClearColor[0], kClearColor[1], kClearColor[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  renderer.draw(view, framebuffer_width, framebuffer_height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace shr::ui
