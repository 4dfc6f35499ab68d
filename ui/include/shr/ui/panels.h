// The ImGui side panel: the sample, browsing, the generator, the layers and a legend.
#pragma once

#include "shr/ui/sample_source.h"
#include "shr/ui/scene.h"

namespace shr::ui {

struct PanelInput {
  const Scene& scene;
  const MapView& map;
  SampleSource& source;
  const HypothesisOverlay* hypothesis;  // the one shown; null without a registration
};

// Builds the panel for this frame (between ImGui::NewFrame and ImGui::Render). Requests go
// into `view` (sample_index, reload, layers); generator edits into the source's settings.
void build_panels(const PanelInput& in, ViewState& view, int framebuffer_height);
// The map layer's colour bar and value range, at the bottom left of the image area.
void build_map_legend(const MapView& map, const ViewState& view, int framebuffer_height);
// The pinned landmark's samples (view.inspect), in a window at the top right.
void build_inspector(const HypothesisOverlay* hypothesis, ViewState& view);
// The samples of the landmark under the cursor (view.hover) as a tooltip.
void build_hover(const HypothesisOverlay* hypothesis, const ViewState& view);
// The dataset table (view.show_review), at the bottom right of the framebuffer: progress,
// failure navigation, the sample's flag and note, the sortable table.
void build_review(DatasetReview* review, ViewState& view, int framebuffer_width,
                  int framebuffer_height);
// The key overlay, centred over everything, when view.show_help (with or without panels).
void build_help(ViewState& view);

}  // namespace shr::ui
