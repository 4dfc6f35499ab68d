#include "shr/ui/commands.h"

#include <algorithm>

namespace shr::ui {

namespace {

// Jumps by blocks of `length` moves (an SP's run, or an iteration): forward to the first
// move of the next block; back to the first move of this block, or of the previous one when
// already there, and from the first block to the initial hypothesis (-1).
int jump(int move, int length, bool forward) {
  if (forward) return move < 0 ? 0 : (move / length + 1) * length;
  if (move <= 0) return -1;
  const int start = move / length * length;
  return start == move ? start - length : start;
}

}  // namespace

void apply(Command command, ViewState& view, const Scene& scene) {
  const Trace* t = scene.registration ? &scene.registration->trace : nullptr;
  const int last = t ? static_cast<int>(t->moves.size()) - 1 : -1;
  const int steps = t && !t->moves.empty() ? std::max(1, t->moves.back().step) : 1;
  const int per_iteration = t ? steps * static_cast<int>(std::max<size_t>(1, t->sp_fps.size())) : 1;
  const auto set_move = [&](int m) {
    if (t) view.move = std::clamp(m, -1, last);
  };
  switch (command) {
    case Command::NextMove:
      set_move(view.move + 1);
      break;
    case Command::PreviousMove:
      set_move(view.move - 1);
      break;
    case Command::NextRun:
      set_move(jump(view.move, steps, true));
      break;
    case Command::PreviousRun:
      set_move(std::max(-1, jump(view.move, steps, false)));
      break;
    case Command::NextIteration:
      set_move(jump(view.move, per_iteration, true));
      break;
    case Command::PreviousIteration:
      set_move(std::max(-1, jump(view.move, per_iteration, false)));
      break;
    case Command::InitialHypothesis:
      set_move(-1);
      break;
    case Command::BestHypothesis:
      if (t) set_move(t->best_move);
      break;
    case Command::FpAllHypothesis:
      if (t) view.move = kMoveFpAll;
      break;
    case Command::FpVisHypothesis:
      if (t) view.move = kMoveFpVis;
      break;
    case Command::NextSample:
      ++view.sample_index;
      break;
    case Command::PreviousSample:
      view.sample_index = std::max(0, view.sample_index - 1);
      break;
    case Command::TogglePanels:
      view.show_panels = !view.show_panels;
      break;
    case Command::ToggleImage:
      view.show_image = !view.show_image;
      break;
    case Command::ToggleMesh:
      view.show_mesh = !view.show_mesh;
      break;
    case Command::ToggleShaded:
      view.show_shaded = !view.show_shaded;
      break;
    case Command::ToggleLandmarks:
      view.show_landmarks = !view.show_landmarks;
      break;
    case Command::ToggleSensiblePoints:
      view.show_hypothesis = !view.show_hypothesis;
      break;
    case Command::ToggleOccluders:
      view.show_occluders = !view.show_occluders;
      break;
    case Command::ToggleDescriptors:
      view.show_descriptors = !view.show_descriptors;
      break;
    case Command::ToggleSamplingLines:
      view.show_sampling_lines = !view.show_sampling_lines;
      break;
    case Command::ToggleRetrieval:
      view.show_retrieval = !view.show_retrieval;
      break;
    case Command::ClearWhatIf:
      view.what_if.reset();
      break;
    case Command::ToggleReview:
      view.show_review = !view.show_review;
      break;
    case Command::NextFailure:
    case Command::PreviousFailure:
    case Command::ToggleFlag:
      view.review_request = command;
      break;
    case Command::NextMapLayer:
      view.map_layer = static_cast<MapLayer>((static_cast<int>(view.map_layer) + 1) % 6);
      break;
    case Command::ToggleBlurredMaps:
      view.map_blurred = !view.map_blurred;
      break;
    case Command::NextPolicy:
      view.policy = static_cast<PolicyKind>((static_cast<int>(view.policy) + 1) % 3);
      break;
    case Command::TogglePlay: {
      const int moves = scene.registration ? static_cast<int>(scene.registration->trace.moves.size()) : 0;
      view.playing = !view.playing && moves > 0;
      if (view.playing && view.move >= moves - 1) view.move = -1;
      view.play_clock = 0;
      break;
    }
    case Command::ToggleHelp:
      view.show_help = !view.show_help;
      break;
    case Command::ResetView:
      view.zoom = 1.0f;
      view.pan = Eigen::Vector2f::Zero();
      break;
  }
}

void advance_playback(ViewState& view, const Scene& scene, double seconds) {
  if (!view.playing) return;
  const int moves = scene.registration ? static_cast<int>(scene.registration->trace.moves.size()) : 0;
  view.play_clock += seconds * view.play_speed;
  const int steps = static_cast<int>(view.play_clock);
  view.play_clock -= steps;
  view.move = std::min(view.move + steps, moves - 1);
  if (view.move >= moves - 1) view.playing = false;
}

const std::vector<KeyHelp>& key_help() {
  static const std::vector<KeyHelp> keys{
      {"Left / Right", "previous / next move"},
      {"Shift+Left / Right", "previous / next SP run (30 moves)"},
      {"Down / Up", "previous / next iteration"},
      {"Home", "the initial hypothesis"},
      {"Space", "play / pause the moves"},
      {"B or End", "the best hypothesis"},
      {"A / V", "the FP(All) / FP(Vis) baseline"},
      {"PgUp / PgDn, [ / ]", "previous / next sample"},
      {"P", "next policy (network, greedy, random): register again"},
      {"H / K", "next map layer / the maps blurred as the score samples them"},
      {"I  M  L  S  O", "image, mesh, landmarks, SPs, occluders on / off"},
      {"Shift+M", "the hypothesis's mesh shaded on / off"},
      {"D  T  G", "tau's samples, sampling lines, retrieved shapes on / off"},
      {"hover a landmark", "its samples and bits (a click pins them, top right)"},
      {"drag an SP", "what-if: core refits and scores the moved hypothesis"},
      {"Backspace", "drop the what-if (any step does too)"},
      {"F2", "the dataset table (a dataset folder only)"},
      {"N / Shift+N", "next / previous failure (the table's metric and threshold)"},
      {"F", "flag the sample, or unflag it (the note is in the table)"},
      {"Tab", "panels on / off"},
      {"wheel, left drag, R", "zoom about the cursor, pan, reset the view"},
      {"Ctrl+S", "save the session"},
      {"F1 or ?", "this help"},
      {"Esc", "quit"},
  };
  return keys;
}

}  // namespace shr::ui
