// The viewer's command layer, without rendering: step and jump semantics and their bounds.
#include "shr/ui/commands.h"

#include <gtest/gtest.h>

namespace shr {
namespace {

// A scene with a registration of 2 iterations x 3 SPs x 4 steps = 24 moves, best at 10.
ui::Scene scene_with_moves() {
  ui::Scene s;
  ui::Registration r;
  r.trace.sp_fps = {6, 11, 18};
  for (int it = 0; it < 2; ++it) {
    for (int sp = 0; sp < 3; ++sp) {
      for (int step = 1; step <= 4; ++step) {
        Move m;
        m.iteration = it, m.sp = sp, m.step = step;
        r.trace.moves.push_back(m);
      }
    }
  }
  r.trace.best_move = 10;
  s.registration = r;
  return s;
}

int after(std::initializer_list<ui::Command> commands, int start = -1) {
  const ui::Scene s = scene_with_moves();
  ui::ViewState v;
  v.move = start;
  for (ui::Command c : commands) apply(c, v, s);
  return v.move;
}

TEST(Commands, StepWithinBounds) {
  using C = ui::Command;
  EXPECT_EQ(after({C::NextMove}), 0);
  EXPECT_EQ(after({C::PreviousMove}), -1);  // the initial hypothesis is the floor
  EXPECT_EQ(after({C::NextMove}, 23), 23);  // the last move is the ceiling
  EXPECT_EQ(after({C::BestHypothesis}), 10);
  EXPECT_EQ(after({C::InitialHypothesis}, 17), -1);
}

TEST(Commands, JumpBySpRunsAndIterations) {
  using C = ui::Command;
  EXPECT_EQ(after({C::NextRun}), 0);
  EXPECT_EQ(after({C::NextRun}, 0), 4);
  EXPECT_EQ(after({C::NextRun}, 5), 8);
  EXPECT_EQ(after({C::NextRun, C::NextRun}, 17), 23);  // clamped to the last move
  EXPECT_EQ(after({C::PreviousRun}, 6), 4);            // to this run's first move
  EXPECT_EQ(after({C::PreviousRun}, 4), 0);            // already there: the previous run
  EXPECT_EQ(after({C::PreviousRun}, 0), -1);
  EXPECT_EQ(after({C::NextIteration}, 3), 12);
  EXPECT_EQ(after({C::PreviousIteration}, 15), 12);
  EXPECT_EQ(after({C::PreviousIteration}, 12), 0);
}

TEST(Commands, WithoutARegistrationMovesDoNothing) {
  ui::ViewState v;
  v.move = -1;
  apply(ui::Command::NextMove, v, ui::Scene{});
  apply(ui::Command::BestHypothesis, v, ui::Scene{});
  EXPECT_EQ(v.move, -1);
}

TEST(Commands, TogglesAndSamples) {
  ui::ViewState v;
  const ui::Scene s;
  apply(ui::Command::ToggleMesh, v, s);
  EXPECT_FALSE(v.show_mesh);
  apply(ui::Command::PreviousSample, v, s);
  EXPECT_EQ(v.sample_index, 0);
  apply(ui::Command::NextSample, v, s);
  EXPECT_EQ(v.sample_index, 1);
  for (int i = 0; i < 6; ++i) apply(ui::Command::NextMapLayer, v, s);
  EXPECT_EQ(v.map_layer, ui::MapLayer::None);  // six layers, round and back
  v.zoom = 3;
  apply(ui::Command::ResetView, v, s);
  EXPECT_EQ(v.zoom, 1.0f);
}

TEST(Commands, PlaybackStepsAtItsSpeedAndStopsAtTheLastMove) {
  const ui::Scene s = scene_with_moves();
  ui::ViewState v;
  v.play_speed = 10;
  apply(ui::Command::TogglePlay, v, s);
  ASSERT_TRUE(v.playing);
  advance_playback(v, s, 0.25);  // 2.5 moves: 2 now, half a move kept
  EXPECT_EQ(v.move, 1);
  advance_playback(v, s, 0.05);  // the kept half and this one make move 3
  EXPECT_EQ(v.move, 2);
  advance_playback(v, s, 100);
  EXPECT_EQ(v.move, 23);
  EXPECT_FALSE(v.playing);  // stopped at the last move
  apply(ui::Command::TogglePlay, v, s);
  EXPECT_TRUE(v.playing);
  EXPECT_EQ(v.move, -1);  // from the last move, play starts over
  apply(ui::Command::TogglePlay, v, s);
  EXPECT_FALSE(v.playing);
  ui::ViewState empty;
  apply(ui::Command::TogglePlay, empty, ui::Scene{});
  EXPECT_FALSE(empty.playing);  // nothing to play
}

TEST(Commands, BaselinesComeBeforeTheInitialHypothesis) {
  using C = ui::Command;
  EXPECT_EQ(after({C::FpAllHypothesis}, 7), ui::kMoveFpAll);
  EXPECT_EQ(after({C::FpVisHypothesis}, 7), ui::kMoveFpVis);
  EXPECT_EQ(after({C::FpAllHypothesis, C::NextMove}), ui::kMoveInitial);  // steps go on from it
  EXPECT_EQ(after({C::FpVisHypothesis, C::BestHypothesis}), 10);
  ui::ViewState v;
  apply(C::FpAllHypothesis, v, ui::Scene{});
  EXPECT_EQ(v.move, ui::kMoveInitial);  // no registration: nothing to show
}

TEST(Commands, HelpTogglesAndListsTheKeys) {
  ui::ViewState v;
  const ui::Scene s;
  apply(ui::Command::ToggleHelp, v, s);
  EXPECT_TRUE(v.show_help);
  apply(ui::Command::ToggleHelp, v, s);
  EXPECT_FALSE(v.show_help);
  bool lists_help = false, lists_policy = false;
  for (const ui::KeyHelp& k : ui::key_help()) {
    lists_help |= std::string(k.keys) == "F1 or ?";
    lists_policy |= std::string(k.keys) == "P";
  }
  EXPECT_TRUE(lists_help);
  EXPECT_TRUE(lists_policy);
}

TEST(Commands, NextPolicyCyclesNetworkGreedyRandom) {
  ui::ViewState v;
  const ui::Scene s;
  EXPECT_EQ(v.policy, PolicyKind::Network);  // the trained networks by default
  apply(ui::Command::NextPolicy, v, s);
  EXPECT_EQ(v.policy, PolicyKind::Greedy);
  apply(ui::Command::NextPolicy, v, s);
  EXPECT_EQ(v.policy, PolicyKind::Random);
  apply(ui::Command::NextPolicy, v, s);
  EXPECT_EQ(v.policy, PolicyKind::Network);
}

}  // namespace
}  // namespace shr
