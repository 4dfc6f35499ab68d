// The ImGui side panel: the sample, browsing, the generator, the layers and a legend.
#pragma once

#include <string>

#include "shr/ui/correction_editor.h"
#include "shr/ui/sample_source.h"
#include "shr/ui/scene.h"
#include "shr/ui/view_state.h"

namespace shr::ui {

struct PanelInput {
  const Scene& scene;
  const MapView& map;
  SampleSource& source;
  const HypothesisOverlay* hypothesis;  // the one shown; null without a registration
  const HypothesisOverlay* compared = nullptr;  // the one it is compared with (compare.h)
  std::string compared_label;
  CorrectionEditor* corrections = nullptr;  // the truth's (the Corrections section)
};

// What the panels keep from one frame to the next; their owner (Studio) keeps it.
struct PanelState {
  std::string note;      // the note being typed in the table, until committed (Enter, leaving)
  int note_for = -1;     // the sample it is of
  int scrolled_to = -1;  // the sample whose row the table last brought into view
};

// Builds the panel for this frame (between ImGui::NewFrame and ImGui::Render). Requests go
// into `view` (the sample index, a reload, the layers); generator edits into the source's
// settings.
void build_panels(const PanelInput& in, ViewState& view, int framebuffer_height);
// The map layer's colour bar and value range, at the bottom left of the image area.
void build_map_legend(const MapView& map, const ViewState& view, int framebuffer_height);
// The pinned landmark's samples (view.nav.inspect), in a window at the top right.
void build_inspector(const HypothesisOverlay* hypothesis, ViewState& view);
// The samples of the landmark under the cursor (view.nav.hover) as a tooltip.
void build_hover(const HypothesisOverlay* hypothesis, const ViewState& view);
// The dataset table (view.review.table), at the bottom right of the framebuffer: progress,
// failure navigation, the sample's flag and note, the sortable table.
void build_review(DatasetReview* review, ViewState& view, PanelState& state,
                  int framebuffer_width, int framebuffer_height);
// The face box being drawn by hand (view.nav.drawing_box), over the image of `image` size.
void build_drawing_box(const ViewState& view, const cv::Size& image, int framebuffer_width,
                       int framebuffer_height);
// The key overlay, centred over everything, when view.layers.help (with or without panels).
void build_help(ViewState& view);

}  // namespace shr::ui
