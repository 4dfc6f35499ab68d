// The ImGui side panel: the model, the pose, the layers and a legend.
#pragma once

#include "shr/ui/scene.h"

namespace shr::ui {

// Builds the panel for this frame (between ImGui::NewFrame and ImGui::Render). Edits go into
// `view`; a pose edit sets view.pose_edited and view.requested_pose.
void build_panels(const Scene& scene, ViewState& view, int framebuffer_height);

}  // namespace shr::ui
