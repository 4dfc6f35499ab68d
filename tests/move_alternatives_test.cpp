#include "shr/registration/move_alternatives.h"

#include <gtest/gtest.h>

#include <limits>

#include "shr/registration/state_descriptor.h"
#include "synthetic_faces.h"

namespace shr {
namespace {

using MoveAlternativesTest = test::SyntheticFaces;

// Greedy takes, at every move, the alternative that scores highest; the one it took scores
// what the trace recorded, from the hypothesis the previous move left.
TEST_F(MoveAlternativesTest, TheGreedyChoiceIsTheBestAlternative) {
  const Sample s = sample(11, 0);
  const RegistrationModel m = registration_model(s);
  GreedyPolicy greedy;
  RefinementParams p;
  p.iterations = 1;
  const Trace t = refine({s, m, visibility_}, greedy, p);
  const ScoreMaps maps = ScoreMaps::from(s);
  const float step = p.step_fraction * s.omega();
  int checked = 0;
  for (size_t i = 1; i < t.moves.size(); ++i) {
    const Move& mv = t.moves[i];
    if (mv.step == 1) continue;  // checked below, against the run's start
    const Eigen::Matrix2Xf& before = t.moves[i - 1].sp_positions;
    EXPECT_TRUE(positions_before(mv, step).isApprox(before, 1e-5f)) << "move " << i;
    const HypothesisQuery q{t.sp_fps, before, t.detected_fps, t.visible, t.visible};
    const MoveAlternatives a = move_alternatives(m, maps, {q, mv.sp, step}, p.weights);
    EXPECT_EQ(a.best(), mv.action) << "move " << i;
    EXPECT_EQ(a.after[static_cast<size_t>(mv.action)].score.s, mv.score.s) << "move " << i;
    EXPECT_EQ(a.before.score.s, t.moves[i - 1].score.s) << "move " << i;
    for (const ScoredPose& other : a.after) EXPECT_LE(other.score.s, mv.score.s);
    ++checked;
  }
  EXPECT_EQ(checked, 3 * 29);
  // A run's first move starts from the iteration's SPs: s^{j,0} = s - reward.
  const Move& first = t.moves[30];
  const HypothesisQuery q{t.sp_fps, positions_before(first, step), t.detected_fps, t.visible,
                          t.visible};
  const MoveAlternatives a = move_alternatives(m, maps, {q, first.sp, step}, p.weights);
  EXPECT_NEAR(a.before.score.s, first.score.s - first.reward, 1e-5f);
  EXPECT_EQ(a.best(), first.action);
}

// SPs at the true FPs (no occlusion) recover the true pose; SP 0 moved one step left of its
// FP, moving it right puts it back on its map's peak: s rises, and right is the best move.
TEST_F(MoveAlternativesTest, MovingAnSpBackOntoItsPeakRaisesS) {
  const Sample s = sample(6, 0, 0.0f);
  const RegistrationModel m = registration_model(s);
  const ScoreMaps maps = ScoreMaps::from(s);
  const std::vector<int> sp_fps = default_sp_fps();
  const Eigen::Matrix2Xf& truth = s.truth->fps;
  const float step = 6.0f;
  Eigen::Matrix2Xf sps(2, 3);
  for (int j = 0; j < 3; ++j) sps.col(j) = truth.col(sp_fps[static_cast<size_t>(j)]);
  sps(0, 0) -= step;
  std::array<bool, kNumFPs> none{}, all;
  all.fill(true);
  // Only the SPs and a few FPs fit the pose, so that the one SP's offset moves it.
  std::array<bool, kNumFPs> few = none;
  few[7] = few[10] = few[18] = true;
  const HypothesisQuery q{sp_fps, sps, truth, few, all};
  const MoveAlternatives a = move_alternatives(m, maps, {q, 0, step});
  EXPECT_EQ(a.best(), Action::Right);
  EXPECT_GT(a.after[static_cast<size_t>(Action::Right)].score.s, a.before.score.s);
  EXPECT_LT(a.after[static_cast<size_t>(Action::Left)].score.s, a.before.score.s);
  // What greedy would do with the same scores.
  GreedyPolicy greedy;
  std::mt19937_64 rng(0);
  const Eigen::VectorXf tau = Eigen::VectorXf::Zero(kStateSize);
  const std::function<float(Action)> score_after = [&](Action act) {
    return score_move(m, maps, {q, 0, step}, act).score.s;
  };
  EXPECT_EQ(greedy.decide({tau, score_after}, rng).action, Action::Right);
}

TEST_F(MoveAlternativesTest, ASpThatIsNotThereIsAnError) {
  const Sample s = sample(6, 0, 0.0f);
  const RegistrationModel m = registration_model(s);
  const ScoreMaps maps = ScoreMaps::from(s);
  const std::vector<int> sp_fps{0};
  const Eigen::Matrix2Xf sps = s.truth->fps.leftCols(1);
  std::array<bool, kNumFPs> all;
  all.fill(true);
  const HypothesisQuery q{sp_fps, sps, s.truth->fps, all, all};
  EXPECT_EQ(test::error_message([&] { score_move(m, maps, {q, 3, 1.0f}, Action::Up); }),
            "move: SP 3 is not one of the 1 SPs");
  EXPECT_EQ(test::error_message([&] { move_alternatives(m, maps, {q, -1, 1.0f}); }),
            "move: SP -1 is not one of the 1 SPs");
  Move mv;
  mv.sp = 2;
  mv.sp_positions = sps;
  EXPECT_EQ(test::error_message([&] { positions_before(mv, 1.0f); }),
            "move: SP 2 is not one of its SPs");
}

TEST(BestAction, IsTheHighestScoreAndTheFirstOnTies) {
  EXPECT_EQ(best_action({0.1f, 0.3f, 0.2f, 0.3f}), Action::Down);
  EXPECT_EQ(best_action({0.5f, 0.5f, 0.5f, 0.5f}), Action::Up);
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(best_action({-inf, -inf, 0.0f, -inf}), Action::Left);
}

}  // namespace
}  // namespace shr
