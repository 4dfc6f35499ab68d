#include "shr/ui/studio.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>

#include "shr/ui/commands.h"
#include "shr/ui/review.h"
#include "shr/ui/view_request.h"

namespace shr::ui {

namespace {

constexpr float kClearColor[3] = {0.09f, 0.09f, 0.11f};

bool same(const std::optional<WhatIf>& a, const std::optional<WhatIf>& b) {
  if (!a || !b) return !a && !b;
  return a->from_move == b->from_move && a->visible == b->visible && a->sps == b->sps;
}

}  // namespace

Studio::Studio(SampleSource& source, ViewState view) : source_(source), view_(std::move(view)) {
  const ViewState asked = view_;
  serve_requests();  // loads the sample (the nearest one in range) and clamps what was asked
  request_error_ = out_of_range_request(asked, source_.size(), scene_);
  if (!request_error_.empty()) view_.messages.error = request_error_;
}

void Studio::serve_review_request() {
  Messages& messages = view_.messages;
  if (!view_.requests.review) return;
  const Command command = *view_.requests.review;
  view_.requests.review.reset();
  DatasetReview* review = source_.review();
  if (!review) {
    messages.status = "no dataset table here: open a dataset folder to review it";
    return;
  }
  const std::vector<ReviewRow> rows = review->rows();
  const int at = std::clamp(view_.nav.sample_index, 0, static_cast<int>(rows.size()) - 1);
  if (command == Command::ToggleFlag) {
    try {
      review->set_flag(at, !rows[static_cast<size_t>(at)].flagged);
      messages.status = (rows[static_cast<size_t>(at)].flagged ? "unflagged " : "flagged ") +
                        rows[static_cast<size_t>(at)].id + " (saved to " + review->csv_path() + ")";
    } catch (const std::exception& e) {
      messages.error = e.what();
    }
    return;
  }
  const bool forward = command == Command::NextFailure;
  const ReviewSettings& settings = view_.review;
  if (const auto next = next_failure(rows, at, forward, settings.metric, settings.threshold, settings.cause)) {
    view_.nav.sample_index = *next;
    messages.status.clear();
  } else {
    messages.status = std::string("no failure ") + (forward ? "after" : "before") +
                      " this sample" + (review->finished() ? "" : " among those registered so far");
  }
}

void Studio::serve_requests() {
  serve_review_request();
  const Corrected corrected = corrections_.serve(scene_, view_);
  if (corrected == Corrected::Previewed) renderer_.upload_truth(scene_.sample);
  Navigation& nav = view_.nav;
  Layers& layers = view_.layers;
  nav.sample_index = std::clamp(nav.sample_index, 0, std::max(0, source_.size() - 1));
  if (nav.policy != source_.engine().policy) {
    source_.engine().policy = nav.policy;
    view_.requests.reload = true;
    // The table registers every sample again with the new policy (its flags are on disk).
    if (const DatasetReview* review = source_.review(); review && review->policy() != nav.policy)
      source_.attach_review(std::make_unique<DatasetReview>(source_.worker_copy(), review->csv_path()));
  }
  if (nav.sample_index != loaded_index_ || view_.requests.reload) {
    view_.requests.reload = false;
    loaded_layer_ = MapLayer::None;
    loaded_map_index_ = -1;
    loaded_move_ = kNoMove;
    if (loaded_index_ >= 0) nav.what_if.reset();  // it was of the previous scene
    loaded_index_ = nav.sample_index;
    try {
      scene_ = source_.load(loaded_index_);
      view_.messages.error.clear();
    } catch (const std::exception& e) {
      scene_ = Scene{};  // show nothing of the old sample under the new one's name
      view_.messages.error = e.what();
    }
    renderer_.upload(scene_);
    compared_for_.reset();
    other_for_.reset();
    // The table's row of a corrected sample from the scene just registered again.
    if (corrected == Corrected::Saved && source_.review()) {
      try {
        source_.review()->update(loaded_index_, scene_);
      } catch (const std::exception& e) {
        view_.messages.error = e.what();
      }
    }
  }
  // After loading, so that its message outlives the load; the reload is the next frame's.
  if (const auto box = view_.requests.face_box) {
    view_.requests.face_box.reset();
    if (source_.set_face_box(nav.sample_index, *box)) {
      view_.requests.reload = true;
    } else {
      view_.messages.error = "these samples take no face box (the synthetic world knows its faces)";
    }
  }
  if (scene_.registration) {
    // Below 0 the reference hypotheses; past the last move means the best one.
    const int moves = static_cast<int>(scene_.registration->trace.moves.size());
    if (nav.move >= moves) nav.move = scene_.registration->trace.best_move;
    nav.move = std::clamp(nav.move, kMoveFpAll, moves - 1);
    if (nav.what_if && nav.what_if->from_move != nav.move) nav.what_if.reset();
    if (nav.move != loaded_move_ || !same(nav.what_if, loaded_what_if_)) {
      loaded_move_ = nav.move;
      loaded_what_if_ = nav.what_if;
      hypothesis_ = nav.what_if ? what_if_at(*scene_.registration, scene_.sample, *nav.what_if)
                                : hypothesis_at(*scene_.registration, nav.move);
      renderer_.upload_hypothesis(&*hypothesis_);
    }
  } else {
    hypothesis_.reset();
  }
  serve_comparison();
  if (layers.map != loaded_layer_ || layers.map_index != loaded_map_index_ ||
      layers.map_blurred != loaded_map_blurred_) {
    loaded_layer_ = layers.map;
    loaded_map_index_ = layers.map_index;
    loaded_map_blurred_ = layers.map_blurred;
    map_ = select_map(scene_, layers.map, layers.map_index, layers.map_blurred);
    renderer_.upload_map(map_);
  }
}

void Studio::serve_comparison() {
  const Comparison& c = view_.compare;
  const ComparedKey key{c, loaded_index_, view_.nav.move};
  if (compared_for_ && *compared_for_ == key) return;
  compared_for_ = key;
  compared_.reset();
  compared_label_.clear();
  if (scene_.registration && c.with == CompareWith::OtherPolicy) {
    const ComparedKey registered{{c.with, c.policy}, loaded_index_, 0};
    if (!other_for_ || !(*other_for_ == registered)) {
      other_for_ = registered;
      // The sample shown, registered again with the other policy: its model and maps are
      // at hand, so nothing is read or detected again.
      Engine engine = source_.engine();
      engine.policy = c.policy;
      Scene other = make_scene(scene_.sample, scene_.registration->registered->model, nullptr, engine);
      other_ = std::move(other.registration);
      if (!other_) view_.messages.error = "cannot compare: " + other.note;
    }
    if (other_) {
      // The same move of the other registration (its last when it made fewer).
      const int move = std::clamp(view_.nav.move, kMoveFpAll,
                                  static_cast<int>(other_->trace.moves.size()) - 1);
      compared_ = hypothesis_at(*other_, move);
      compared_label_ = comparison_label(c, move);
    }
  } else if (scene_.registration) {
    if (const auto move = compared_move(*scene_.registration, view_.nav.move, c.with)) {
      compared_ = hypothesis_at(*scene_.registration, *move);
      compared_label_ = comparison_label(c, *move);
    }
  }
  renderer_.upload_compared(compared_ ? &*compared_ : nullptr);
}

void Studio::frame(int w, int h) {
  serve_requests();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  const HypothesisOverlay* shown = hypothesis_ ? &*hypothesis_ : nullptr;
  if (view_.layers.panels)
    build_panels({scene_, map_, source_, shown, compared(), compared_label_, &corrections_}, view_, h);
  build_map_legend(map_, view_, h);
  build_inspector(shown, view_);
  build_review(source_.review(), view_, panels_, w, h);
  build_hover(shown, view_);
  build_drawing_box(view_, scene_.sample.image.size(), w, h);
  build_help(view_);
  ImGui::Render();

  glViewport(0, 0, w, h);
  glClearColor(kClearColor[0], kClearColor[1], kClearColor[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  renderer_.draw(view_, w, h);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace shr::ui
