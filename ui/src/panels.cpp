#include "shr/ui/panels.h"

#include <imgui.h>

#include <algorithm>

#include "shr/ui/overlay_renderer.h"

namespace shr::ui {

namespace {

ImVec4 color(const std::array<float, 3>& rgb) { return {rgb[0], rgb[1], rgb[2], 1.0f}; }

// A titled section (ImGui 1.86 has no SeparatorText).
void section(const char* title) {
  ImGui::Spacing();
  ImGui::TextColored(ImVec4(0.55f, 0.75f, 1.0f, 1.0f), "%s", title);
  ImGui::Separator();
}

// A legend entry: a disc or a ring in the layer's colour, then its label.
void legend_marker(const std::array<float, 3>& rgb, bool ring, const char* label) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float r = 0.35f * ImGui::GetTextLineHeight();
  const ImVec2 c(p.x + r + 2, p.y + 0.5f * ImGui::GetTextLineHeight());
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImU32 col = ImGui::GetColorU32(color(rgb));
  if (ring) {
    draw->AddCircle(c, r, col, 16, 2.0f);
  } else {
    draw->AddCircleFilled(c, r, col, 16);
  }
  ImGui::Dummy(ImVec2(2 * r + 6, ImGui::GetTextLineHeight()));
  ImGui::SameLine();
  ImGui::TextUnformatted(label);
}

void model_section(const Scene& scene) {
  section("Model");
  ImGui::TextWrapped("%s", scene.model_name.c_str());
  ImGui::Text("%d vertices, %d triangles", scene.vertex_count,
              static_cast<int>(scene.triangles.cols()));
  const auto hidden = [](const auto& flags) {
    return static_cast<int>(std::count(flags.begin(), flags.end(), true));
  };
  ImGui::Text("self-occluded: %d of 19 FPs, %d of 21 NFPs",
              hidden(scene.projected.fp_self_occluded), hidden(scene.projected.nfp_self_occluded));
}

void pose_section(const Scene& scene, ViewState& view) {
  section("Pose (degrees)");
  SamplePose pose = view.pose_edited ? view.requested_pose : scene.pose;
  bool edited = ImGui::SliderFloat("yaw", &pose.yaw, -90.0f, 90.0f, "%.0f");
  edited |= ImGui::SliderFloat("pitch", &pose.pitch, -30.0f, 30.0f, "%.0f");
  edited |= ImGui::SliderFloat("roll", &pose.roll, -30.0f, 30.0f, "%.0f");
  if (edited) {
    view.requested_pose = pose;
    view.pose_edited = true;
  }
}

void layers_section(ViewState& view) {
  section("Layers");
  ImGui::Checkbox("image", &view.show_image);
  ImGui::SameLine(110);
  ImGui::SliderFloat("##image_opacity", &view.image_opacity, 0.0f, 1.0f, "opacity %.2f");
  ImGui::Checkbox("mesh", &view.show_mesh);
  ImGui::SameLine(110);
  ImGui::SliderFloat("##mesh_opacity", &view.mesh_opacity, 0.0f, 1.0f, "opacity %.2f");
  ImGui::Checkbox("FPs (19)", &view.show_fps);
  ImGui::SameLine(110);
  ImGui::Checkbox("NFPs (21)", &view.show_nfps);
  ImGui::SliderFloat("marker size", &view.marker_size, 3.0f, 24.0f, "%.0f px");
}

void legend_section() {
  section("Legend");
  legend_marker(kFpColor, false, "FP, visible");
  legend_marker(kFpColor, true, "FP, self-occluded");
  legend_marker(kNfpColor, false, "NFP (contour marched for the pose)");
  legend_marker(kNfpColor, true, "NFP, self-occluded");
  ImGui::TextColored(color(kMeshColor), "---");
  ImGui::SameLine();
  ImGui::TextUnformatted("mesh, weak-perspective projection");
}

}  // namespace

void build_panels(const Scene& scene, ViewState& view, int framebuffer_height) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(kPanelWidth),
                                  static_cast<float>(framebuffer_height)));
  ImGui::Begin("SHR Studio", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  if (!view.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", view.error.c_str());
    ImGui::PopStyleColor();
  }
  model_section(scene);
  pose_section(scene, view);
  layers_section(view);
  legend_section();
  section("Keys");
  ImGui::TextWrapped("Tab panels  I image  M mesh  F FPs  N NFPs  wheel zoom  drag pan  "
                     "R reset view  Esc quit");
  ImGui::End();
}

}  // namespace shr::ui
