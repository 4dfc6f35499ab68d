// The ImGui side panel: the sample, browsing, the generator, the layers and a legend.
#pragma once

#include "shr/ui/sample_source.h"
#include "shr/ui/scene.h"

namespace shr::ui {

struct PanelInput {
  const Scene& scene;
  const MapView& map;
  SampleSource& source;
};

// Builds the panel for this frame (between ImGui::NewFrame and ImGui::Render). Requests go
// into `view` (sample_index, reload, layers); generator edits into the source's settings.
void build_panels(const PanelInput& in, ViewState& view, int framebuffer_height);
// The key overlay, centred over everything, when view.show_help (with or without panels).
void build_help(ViewState& view);

}  // namespace shr::ui
