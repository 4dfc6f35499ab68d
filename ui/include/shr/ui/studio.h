// The viewer's state machine, the same in the window and headless: a sample source, the
// scene of the current sample, the map layer, the renderer, and the view. Each frame serves
// the requests the panels and keys left in the view (another sample, another map), then
// draws.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "shr/ui/correction_editor.h"
#include "shr/ui/overlay_renderer.h"
#include "shr/ui/panels.h"
#include "shr/ui/sample_source.h"
#include "shr/ui/scene.h"
#include "shr/ui/view_state.h"

namespace shr::ui {

class Studio {
 public:
  // Needs a current OpenGL 3.3 core context and an ImGui context with its OpenGL3 backend.
  Studio(SampleSource& source, ViewState view);

  // One frame into the current framebuffer: serve requests, clear, draw, panels on top.
  // Call after the platform backend's NewFrame (GLFW) or after setting io.DisplaySize.
  void frame(int framebuffer_width, int framebuffer_height);

  ViewState& view() { return view_; }
  const Scene& scene() const { return scene_; }
  // What the first view asked for out of range (view_request.h; shown as the panel's error,
  // and the nearest view in range is shown); empty when all was in range.
  const std::string& request_error() const { return request_error_; }
  CorrectionEditor& corrections() { return corrections_; }
  // The hypothesis shown (a move, a reference one or a what-if); none without a registration.
  const HypothesisOverlay* hypothesis() const { return hypothesis_ ? &*hypothesis_ : nullptr; }
  // The hypothesis it is compared with (view.compare), and what it is; none when not comparing.
  const HypothesisOverlay* compared() const { return compared_ ? &*compared_ : nullptr; }
  const std::string& compared_label() const { return compared_label_; }

 private:
  void serve_requests();
  void serve_review_request();
  void serve_comparison();
  SampleSource& source_;
  ViewState view_;
  PanelState panels_;
  CorrectionEditor corrections_;
  Scene scene_;
  MapView map_;
  OverlayRenderer renderer_;
  int loaded_index_ = -1;
  MapLayer loaded_layer_ = MapLayer::None;
  int loaded_map_index_ = -1;
  bool loaded_map_blurred_ = false;
  static constexpr int kNoMove = std::numeric_limits<int>::min();  // nothing uploaded
  int loaded_move_ = kNoMove;
  std::optional<WhatIf> loaded_what_if_;
  std::optional<HypothesisOverlay> hypothesis_;
  // The comparison: what was compared last (to redo it only on a change), the other policy's
  // registration of the sample, and the compared hypothesis.
  struct ComparedKey {
    Comparison with;
    int sample = -1, move = kNoMove;
    bool operator==(const ComparedKey& o) const {
      return with.with == o.with.with && with.policy == o.with.policy && sample == o.sample &&
             move == o.move;
    }
  };
  std::optional<ComparedKey> compared_for_;
  std::optional<Registration> other_;
  std::optional<ComparedKey> other_for_;  // its sample and policy
  std::optional<HypothesisOverlay> compared_;
  std::string compared_label_;
  std::string request_error_;
};

}  // namespace shr::ui
