#include "shr/ui/commands.h"

#include <algorithm>
#include <map>

#include "shr/ui/layers.h"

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
    if (t) view.nav.move = std::clamp(m, -1, last);
  };
  if (const LayerRow* row = layer_row(command)) {
    view.layers.*row->shown = !(view.layers.*row->shown);
    return;
  }
  switch (command) {
    case Command::NextMove:
      set_move(view.nav.move + 1);
      break;
    case Command::PreviousMove:
      set_move(view.nav.move - 1);
      break;
    case Command::NextRun:
      set_move(jump(view.nav.move, steps, true));
      break;
    case Command::PreviousRun:
      set_move(std::max(-1, jump(view.nav.move, steps, false)));
      break;
    case Command::NextIteration:
      set_move(jump(view.nav.move, per_iteration, true));
      break;
    case Command::PreviousIteration:
      set_move(std::max(-1, jump(view.nav.move, per_iteration, false)));
      break;
    case Command::InitialHypothesis:
      set_move(-1);
      break;
    case Command::BestHypothesis:
      if (t) set_move(t->best_move);
      break;
    case Command::FpAllHypothesis:
      if (t) view.nav.move = kMoveFpAll;
      break;
    case Command::FpVisHypothesis:
      if (t) view.nav.move = kMoveFpVis;
      break;
    case Command::NextSample:
      ++view.nav.sample_index;
      break;
    case Command::PreviousSample:
      view.nav.sample_index = std::max(0, view.nav.sample_index - 1);
      break;
    case Command::ClearWhatIf:
      view.nav.what_if.reset();
      break;
    case Command::ToggleReview:
      view.review.table = !view.review.table;
      break;
    case Command::NextFailure:
    case Command::PreviousFailure:
    case Command::ToggleFlag:
      view.requests.review = command;
      break;
    case Command::ToggleOccluded:
    case Command::UndoCorrection:
    case Command::RedoCorrection:
      view.requests.correction = command;
      break;
    case Command::NextMapLayer:
      view.layers.map = static_cast<MapLayer>((static_cast<int>(view.layers.map) + 1) % 6);
      break;
    case Command::NextPolicy:
      view.nav.policy = static_cast<PolicyKind>((static_cast<int>(view.nav.policy) + 1) % 3);
      break;
    case Command::TogglePlay: {
      const int moves = scene.registration ? static_cast<int>(scene.registration->trace.moves.size()) : 0;
      view.playback.playing = !view.playback.playing && moves > 0;
      if (view.playback.playing && view.nav.move >= moves - 1) view.nav.move = -1;
      view.playback.clock = 0;
      break;
    }
    case Command::ResetView:
      view.camera = Camera{};
      break;
    default:  // the layers' toggles, above
      break;
  }
}

void advance_playback(ViewState& view, const Scene& scene, double seconds) {
  if (!view.playback.playing) return;
  const int moves = scene.registration ? static_cast<int>(scene.registration->trace.moves.size()) : 0;
  view.playback.clock += seconds * view.playback.speed;
  const int steps = static_cast<int>(view.playback.clock);
  view.playback.clock -= steps;
  view.nav.move = std::min(view.nav.move + steps, moves - 1);
  if (view.nav.move >= moves - 1) view.playback.playing = false;
}

const std::vector<KeyHelp>& key_help() {
  static const std::vector<KeyHelp> keys = [] {
    std::vector<KeyHelp> k{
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
    };
    // The layers' lines, in the order of their first rows; the help lists letter keys only
    // (GLFW's codes for letters are their ASCII capitals).
    std::map<int, size_t> line_at;
    for (const LayerRow& row : layer_table()) {
      if (row.help_line == 0) continue;
      const std::string key = std::string(row.shift ? "Shift+" : "") + static_cast<char>(row.key);
      const auto [at, first] = line_at.emplace(row.help_line, k.size());
      if (first) {
        k.push_back({key, row.help});
      } else {
        k[at->second].keys += "  " + key;
        k[at->second].what += std::string(", ") + row.help;
      }
    }
    for (const auto& line : line_at) k[line.second].what += " on / off";
    k.insert(k.end(),
             {
                 {"hover a landmark", "its samples and bits (a click pins them, top right)"},
                 {"drag an SP", "what-if: core refits and scores the moved hypothesis"},
                 {"Shift+drag", "draw the face box by hand: detected and registered again around it"},
                 {"Backspace", "drop the what-if (any step does too)"},
                 {"F2", "the dataset table (a dataset folder only)"},
                 {"N / Shift+N", "next / previous failure (the table's metric, threshold and cause)"},
                 {"F", "flag the sample, or unflag it (the note is in the table)"},
                 {"drag a true landmark", "correct it: saved to the sample's file, registered again"},
                 {"U", "the picked true landmark occluded (unseen), or visible"},
                 {"Ctrl+Z / Ctrl+Y", "undo / redo a correction (Ctrl+Shift+Z redoes too)"},
                 {"Tab", "panels on / off"},
                 {"wheel, left drag, R", "zoom about the cursor, pan, reset the view"},
                 {"Ctrl+S", "save the session"},
                 {"F1 or ?", "this help"},
                 {"Esc", "quit"},
             });
    return k;
  }();
  return keys;
}

}  // namespace shr::ui
