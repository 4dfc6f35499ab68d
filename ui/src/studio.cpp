#include "shr/ui/studio.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>

#include "shr/ui/commands.h"
#include "shr/ui/panels.h"
#include "shr/ui/review.h"

namespace shr::ui {

namespace {

constexpr float kClearColor[3] = {0.09f, 0.09f, 0.11f};

bool same(const std::optional<WhatIf>& a, const std::optional<WhatIf>& b) {
  if (!a || !b) return !a && !b;
  return a->from_move == b->from_move && a->visible == b->visible && a->sps == b->sps;
}

}  // namespace

Studio::Studio(SampleSource& source, ViewState view) : source_(source), view_(std::move(view)) {
  serve_requests();
}

void Studio::serve_review_request() {
  if (!view_.review_request) return;
  const Command command = *view_.review_request;
  view_.review_request.reset();
  DatasetReview* review = source_.review();
  if (!review) {
    view_.status = "no dataset table here: open a dataset folder to review it";
    return;
  }
  const std::vector<ReviewRow> rows = review->rows();
  const int at = std::clamp(view_.sample_index, 0, static_cast<int>(rows.size()) - 1);
  if (command == Command::ToggleFlag) {
    try {
      review->set_flag(at, !rows[static_cast<size_t>(at)].flagged);
      view_.status = (rows[static_cast<size_t>(at)].flagged ? "unflagged " : "flagged ") +
                     rows[static_cast<size_t>(at)].id + " (saved to " + review->csv_path() + ")";
    } catch (const std::exception& e) {
      view_.error = e.what();
    }
    return;
  }
  const bool forward = command == Command::NextFailure;
  if (const auto next = next_failure(rows, at, forward, view_.review_metric, view_.review_threshold)) {
    view_.sample_index = *next;
    view_.status.clear();
  } else {
    view_.status = std::string("no failure ") + (forward ? "after" : "before") + " this sample" +
                   (review->finished() ? "" : " among those registered so far");
  }
}

void Studio::serve_requests() {
  serve_review_request();
  view_.sample_index = std::clamp(view_.sample_index, 0, std::max(0, source_.size() - 1));
  if (view_.policy != source_.engine().policy) {
    source_.engine().policy = view_.policy;
    view_.reload = true;
    // The table registers every sample again with the new policy (its flags are on disk).
    if (const DatasetReview* review = source_.review(); review && review->policy() != view_.policy)
      source_.attach_review(std::make_unique<DatasetReview>(source_.worker_copy(), review->csv_path()));
  }
  if (view_.sample_index != loaded_index_ || view_.reload) {
    view_.reload = false;
    loaded_layer_ = MapLayer::None;
    loaded_map_index_ = -1;
    loaded_move_ = kNoMove;
    if (loaded_index_ >= 0) view_.what_if.reset();  // it was of the previous scene
    loaded_index_ = view_.sample_index;
    try {
      scene_ = source_.load(loaded_index_);
      view_.error.clear();
    } catch (const std::exception& e) {
      scene_ = Scene{};  // show nothing of the old sample under the new one's name
      view_.error = e.what();
    }
    renderer_.upload(scene_);
  }
  if (scene_.registration) {
    // Below 0 the reference hypotheses; past the last move means the best one.
    const int moves = static_cast<int>(scene_.registration->trace.moves.size());
    if (view_.move >= moves) view_.move = scene_.registration->trace.best_move;
    view_.move = std::clamp(view_.move, kMoveFpAll, moves - 1);
    if (view_.what_if && view_.what_if->from_move != view_.move) view_.what_if.reset();
    if (view_.move != loaded_move_ || !same(view_.what_if, loaded_what_if_)) {
      loaded_move_ = view_.move;
      loaded_what_if_ = view_.what_if;
      hypothesis_ = view_.what_if ? what_if_at(*scene_.registration, scene_.sample, *view_.what_if)
                                  : hypothesis_at(*scene_.registration, view_.move);
      renderer_.upload_hypothesis(&*hypothesis_);
      shaded_uploaded_ = false;
    }
    // Shading costs a CPU render: only when the layer is on, once per hypothesis.
    if (view_.show_shaded && hypothesis_->valid && !shaded_uploaded_) {
      renderer_.upload_shaded(shaded_mesh(*scene_.registration, hypothesis_->pose,
                                          scene_.sample.image.size()));
      shaded_uploaded_ = true;
    }
  } else {
    hypothesis_.reset();
  }
  if (view_.map_layer != loaded_layer_ || view_.map_index != loaded_map_index_ ||
      view_.map_blurred != loaded_map_blurred_) {
    loaded_layer_ = view_.map_layer;
    loaded_map_index_ = view_.map_index;
    loaded_map_blurred_ = view_.map_blurred;
    map_ = select_map(scene_, view_.map_layer, view_.map_index, view_.map_blurred);
    renderer_.upload_map(map_);
  }
}

void Studio::frame(int w, int h) {
  serve_requests();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  const HypothesisOverlay* shown = hypothesis_ ? &*hypothesis_ : nullptr;
  if (view_.show_panels) build_panels({scene_, map_, source_, shown}, view_, h);
  build_map_legend(map_, view_, h);
  build_inspector(shown, view_);
  build_review(source_.review(), view_, w, h);
  build_hover(shown, view_);
  build_help(view_);
  ImGui::Render();

  glViewport(0, 0, w, h);
  glClearColor(kClearColor[0], kClearColor[1], kClearColor[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  renderer_.draw(view_, w, h);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace shr::ui
