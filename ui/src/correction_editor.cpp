#include "shr/ui/correction_editor.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "shr/ui/commands.h"

namespace shr::ui {

namespace {

namespace fs = std::filesystem;

std::string describe(const LandmarkEdit& e, const GroundTruth& after) {
  const std::string label = landmark_label(e.landmark);
  if (!e.moved_to) return label + (is_occluded(after, e.landmark) ? " marked occluded" : " marked visible");
  char where[64];
  std::snprintf(where, sizeof where, " moved to (%.1f, %.1f)", e.moved_to->x(), e.moved_to->y());
  return label + where;
}

}  // namespace

std::string why_not_correctable(const Scene& scene) {
  if (!scene.sample.truth) return "the sample has no ground truth";
  if (scene.entry.empty()) return "the sample is generated, not read from a file (shr synth writes it)";
  const fs::path ext = fs::path(scene.entry).extension();
  if (ext != ".pts" && ext != ".json") return "only a sample .json or a 300-W .pts is written back";
  return "";
}

void CorrectionEditor::press(const LandmarkRef& landmark) {
  picked_ = landmark;
  dragging_ = true;
  released_ = false;
  dragged_to_.reset();
}

void CorrectionEditor::drag_to(const Eigen::Vector2f& p) {
  if (dragging_) dragged_to_ = p;
}

void CorrectionEditor::release() { released_ = dragging_; }

Corrected CorrectionEditor::serve(Scene& scene, ViewState& view) {
  if (scene.entry != entry_) *this = CorrectionEditor(), entry_ = scene.entry;
  const std::optional<Command> command = view.requests.correction;
  view.requests.correction.reset();
  if (const std::string why = why_not_correctable(scene); !why.empty()) {
    if (command) view.messages.status = "nothing to correct: " + why;
    dragging_ = released_ = false;
    return Corrected::Nothing;
  }
  if (dragging_ && dragged_to_) {
    const cv::Size size = scene.sample.image.size();
    const Eigen::Vector2f p(std::clamp(dragged_to_->x(), -0.5f, size.width - 0.5f),
                            std::clamp(dragged_to_->y(), -0.5f, size.height - 0.5f));
    if (!before_drag_) before_drag_ = scene.sample.truth;
    scene.sample.truth = before_drag_;
    if (!released_) {
      apply_edit(*scene.sample.truth, {*picked_, p}, size);  // p lies in the image
      return Corrected::Previewed;
    }
    dragging_ = released_ = false;
    dragged_to_.reset();
    before_drag_.reset();
    edit(scene, {*picked_, p}, view);
    return Corrected::Saved;
  }
  if (released_) dragging_ = released_ = false;  // a click: the pick alone
  if (command == Command::ToggleOccluded) {
    if (!picked_) {
      view.messages.status = "click a true landmark first, then U toggles its occluded flag";
    } else if (!keeps_occlusion_flags(scene.entry)) {
      view.messages.status = "a 300-W .pts file keeps no occlusion flags: only moves are saved";
    } else {
      edit(scene, {*picked_, std::nullopt}, view);
      return Corrected::Saved;
    }
  }
  if (command == Command::UndoCorrection || command == Command::RedoCorrection) {
    const bool undo = command == Command::UndoCorrection;
    if (!edits_ || !(undo ? edits_->undo() : edits_->redo())) {
      view.messages.status = undo ? "no correction to undo" : "no correction to redo";
      return Corrected::Nothing;
    }
    if (!save(undo ? "undone" : "redone", view)) undo ? edits_->redo() : edits_->undo();
    return Corrected::Saved;
  }
  return Corrected::Nothing;
}

void CorrectionEditor::edit(const Scene& scene, const LandmarkEdit& e, ViewState& view) {
  if (!edits_) edits_.emplace(*scene.sample.truth, scene.sample.image.size());
  try {
    edits_->add(e);
  } catch (const std::exception& x) {
    view.messages.error = x.what();
    view.requests.reload = true;  // the truth as it was, not a preview
    return;
  }
  if (!save(describe(e, edits_->truth()), view)) edits_->undo();
}

bool CorrectionEditor::save(const std::string& done, ViewState& view) {
  view.requests.reload = true;  // the file's truth, registered again, even when not written
  try {
    save_correction(entry_, edits_->truth());
  } catch (const std::exception& x) {
    view.messages.error = std::string(x.what()) + " (the edit is dropped)";
    return false;
  }
  view.messages.error.clear();
  view.messages.status = done + "; saved to " + entry_;
  return true;
}

void build_corrections_section(CorrectionEditor& editor, const Scene& scene, ViewState& view) {
  if (!ImGui::CollapsingHeader("Corrections", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextWrapped("Drag a true landmark to move it; each edit is saved to %s at once and "
                     "the sample registered again.",
                     fs::path(scene.entry).filename().c_str());
  const auto request = [&](const char* label, Command c, bool enabled) {
    if (!enabled) ImGui::BeginDisabled();
    if (ImGui::Button(label)) view.requests.correction = c;
    if (!enabled) ImGui::EndDisabled();
  };
  if (const auto& l = editor.picked()) {
    const bool occluded = is_occluded(*scene.sample.truth, *l);
    ImGui::TextWrapped("picked: %s, %s", landmark_label(*l).c_str(), occluded ? "occluded" : "visible");
    request(occluded ? "mark visible (U)" : "mark occluded (U)", Command::ToggleOccluded,
            keeps_occlusion_flags(scene.entry));
  } else {
    ImGui::TextDisabled("click a true landmark to pick it");
  }
  const Corrections* c = editor.corrections();
  request("undo (Ctrl+Z)", Command::UndoCorrection, c && c->applied() > 0);
  ImGui::SameLine();
  request("redo (Ctrl+Y)", Command::RedoCorrection, c && c->redoable() > 0);
  if (c) ImGui::Text("%d edits here, %d to redo", c->applied(), c->redoable());
  if (is_corrected(scene.entry))
    ImGui::TextWrapped("original kept in %s", fs::path(kept_original_path(scene.entry)).filename().c_str());
}

}  // namespace shr::ui
