// An ImGui context with the OpenGL3 backend, set up the same way for the window and for
// headless rendering, torn down in reverse order.
#pragma once

namespace shr::ui {

class ImGuiSession {
 public:
  // Needs a current OpenGL 3.3 core context. No imgui.ini is read or written: the layout
  // is the program's, not the working directory's.
  ImGuiSession();
  ~ImGuiSession();
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
};

}  // namespace shr::ui
