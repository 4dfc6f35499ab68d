#include "shr/registration/inner_loop_floor.h"

#include <gtest/gtest.h>

#include "shr/registration/registration_setup.h"
#include "synthetic_faces.h"

namespace shr {
namespace {

using InnerLoopFloor = test::SyntheticFaces;

// In the first iteration every SP's run starts from the initial SPs, as the floor's runs do:
// the floor scores the hypotheses the registration visited, each run's start and its first
// T1 - 1 moves, so its sum of s is known from the trace.
TEST_F(InnerLoopFloor, VisitsTheRegistrationsHypothesesOfTheFirstIteration) {
  const Sample s = sample(8, 1);
  const RegistrationModel m = registration_model(s);
  const RegistrationSetup setup({}, {PolicyKind::Network});
  RefinementParams p;
  p.iterations = 1;
  p.steps = 12;
  const Trace t = refine({s, m, visibility_}, *setup.make_policy(PolicyKind::Network, &s), p);
  ASSERT_FALSE(t.moves.empty());
  double expected = 0;
  for (size_t j = 0; j < p.sp_fps.size(); ++j) {
    expected += t.initial.score.s;
    for (int step = 1; step < p.steps; ++step)
      expected += t.moves[j * static_cast<size_t>(p.steps) + static_cast<size_t>(step) - 1].score.s;
  }
  const ScoreMaps maps = ScoreMaps::from(s, p.blur);
  const auto policy = setup.make_policy(PolicyKind::Network, &s);
  const FloorRun run = run_inner_loop_floor(m, maps, t, *policy, p, p.step_fraction * s.omega());
  EXPECT_EQ(run.moves, 3 * p.steps);
  EXPECT_NEAR(run.score_sum, expected, 1e-5);
}

TEST_F(InnerLoopFloor, NeedsATraceWithMoves) {
  const Sample s = sample(8, 1);
  const RegistrationModel m = registration_model(s);
  Trace t;
  t.sample_id = "x7";
  GreedyPolicy greedy;
  const ScoreMaps maps = ScoreMaps::from(s);
  EXPECT_EQ(test::error_message([&] { run_inner_loop_floor(m, maps, t, greedy, {}, 1.0f); }),
            "inner-loop floor: trace of x7 has no moves");
}

}  // namespace
}  // namespace shr
