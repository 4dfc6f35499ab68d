// The window's corrections of the ground truth (core's corrections.h): a true landmark picked
// and dragged with the mouse, its occluded flag toggled, undo and redo; each edit is saved to
// the sample's own file and the sample registered again at once.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "shr/data/corrections.h"
#include "shr/ui/scene.h"
#include "shr/ui/view_state.h"

namespace shr::ui {

// Why the scene's truth cannot be corrected ("" when it can): no truth, or not read from a
// sample's file.
std::string why_not_correctable(const Scene& scene);

// What serving a frame did to the scene.
enum class Corrected {
  Nothing,
  Previewed,  // a drag under way: the scene's truth shows the landmark at the cursor
  Saved,      // an edit, undo or redo written to the entry (or refused); the scene reloads
};

class CorrectionEditor {
 public:
  // The mouse (the window): a press picks a true landmark and starts its drag, which follows
  // `drag_to` until `release` makes it one edit. A press elsewhere keeps the pick.
  void press(const LandmarkRef& landmark);
  void drag_to(const Eigen::Vector2f& image_point);
  void release();
  bool dragging() const { return dragging_; }

  // Serves the mouse and view.requests.correction on the scene: a preview is written into
  // scene.sample.truth; an edit is saved through core, and view.requests.reload asks for the
  // scene anew. What went wrong goes to view.messages.
  Corrected serve(Scene& scene, ViewState& view);

  const std::optional<LandmarkRef>& picked() const { return picked_; }
  // The edit list of the entry shown (none before its first edit).
  const Corrections* corrections() const { return edits_ ? &*edits_ : nullptr; }

 private:
  void edit(const Scene& scene, const LandmarkEdit& e, ViewState& view);
  // Writes the edits' truth to the entry; false (said in view) when it could not.
  bool save(const std::string& done, ViewState& view);
  std::string entry_;  // the entry the edits and the pick are of
  std::optional<Corrections> edits_;
  std::optional<LandmarkRef> picked_;
  bool dragging_ = false, released_ = false;
  std::optional<Eigen::Vector2f> dragged_to_;
  std::optional<GroundTruth> before_drag_;  // the truth the preview replaces
};

// The panel's section, for a scene that can be corrected: the pick, its flag, undo / redo,
// where the edits go.
void build_corrections_section(CorrectionEditor& editor, const Scene& scene, ViewState& view);

}  // namespace shr::ui
