#include "shr/registration/refinement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "shr/evaluation/evaluation.h"
#include "shr/evaluation/summary.h"
#include "shr/registration/trace_io.h"
#include "synthetic_faces.h"
#include "test_support.h"

namespace shr {
namespace {

using Refinement = test::SyntheticFaces;

TEST_F(Refinement, VisitsNT1T2HypothesesAndReturnsTheBest) {
  const Sample s = sample(1, 0);
  const RegistrationModel m = registration_model(s);
  GreedyPolicy greedy;
  RefinementParams p;
  const Trace t = refine({s, m, visibility_}, greedy, p);
  ASSERT_EQ(t.moves.size(), 3u * 30u * 4u);
  float best = t.initial.score.s;
  int best_index = -1;
  for (size_t i = 0; i < t.moves.size(); ++i) {
    const Move& mv = t.moves[i];
    EXPECT_EQ(mv.iteration, static_cast<int>(i / 90));
    EXPECT_EQ(mv.sp, static_cast<int>(i / 30 % 3));
    EXPECT_EQ(mv.step, static_cast<int>(i % 30 + 1));
    EXPECT_EQ(mv.state.size(), 544);
    if (mv.score.s > best) best = mv.score.s, best_index = static_cast<int>(i);
  }
  EXPECT_EQ(t.best_move, best_index);
  EXPECT_FLOAT_EQ(t.best.score.s, best);
  EXPECT_GE(t.best.score.s, t.initial.score.s);  // never below the start
}

TEST_F(Refinement, DecodesXaSubPixelByDefaultAndAtTheMapsMaximumAsThePaper) {
  GreedyPolicy greedy;
  RefinementParams dark, argmax;
  dark.steps = argmax.steps = 1;
  argmax.peak.method = PeakMethod::argmax;
  double dark_error = 0, argmax_error = 0;
  for (int i = 0; i < 6; ++i) {
    const Sample s = sample(40 + i, 0, 0.0f);
    const RegistrationModel m = registration_model(s);
    const Trace a = refine({s, m, visibility_}, greedy, argmax), d = refine({s, m, visibility_}, greedy, dark);
    for (int k = 0; k < kNumFPs; ++k) {
      const Eigen::Vector2f cell = s.fp_maps->to_map(a.detected_fps.col(k));
      EXPECT_NEAR(cell.x(), std::round(cell.x()), 1e-3f);
      EXPECT_NEAR(cell.y(), std::round(cell.y()), 1e-3f);
      EXPECT_LE((s.fp_maps->to_map(d.detected_fps.col(k)) - cell).cwiseAbs().maxCoeff(), 0.5f + 1e-4f);
    }
    dark_error += (d.detected_fps - s.truth->fps).colwise().norm().mean();
    argmax_error += (a.detected_fps - s.truth->fps).colwise().norm().mean();
  }
  EXPECT_LT(dark_error, 0.9 * argmax_error);  // the synthetic maps are Gaussians about the truth
}

TEST_F(Refinement, GreedyNeverEndsBelowItsStartAndImprovesOnAverage) {
  GreedyPolicy greedy;
  double gain = 0;
  for (int i = 0; i < 6; ++i) {
    const Sample s = sample(2, i, 0.25f);
    const RegistrationModel m = registration_model(s);
    const Trace t = refine({s, m, visibility_}, greedy);
    EXPECT_GE(t.best.score.s, t.initial.score.s);
    gain += t.best.score.s - t.initial.score.s;
    // Moves are ε2 · ω pixels.
    const Eigen::Vector2f d = t.moves[0].sp_positions.col(0) - t.init.positions.col(0);
    EXPECT_NEAR(d.norm(), 0.01f * s.omega(), 1e-3f);
  }
  EXPECT_GT(gain, 0.0);
}

TEST_F(Refinement, IsDeterministicAndTheTraceRoundTrips) {
  const Sample s = sample(3, 1);
  const RegistrationModel m = registration_model(s);
  RandomPolicy random;
  RefinementParams p;
  p.seed = 9;
  p.iterations = 2;
  const Trace a = refine({s, m, visibility_}, random, p),
              b = refine({s, m, visibility_}, random, p);
  ASSERT_EQ(a.moves.size(), b.moves.size());
  for (size_t i = 0; i < a.moves.size(); ++i) {
    EXPECT_EQ(a.moves[i].action, b.moves[i].action);
    EXPECT_EQ(a.moves[i].score.s, b.moves[i].score.s);
  }
  const auto dir = test::scratch_dir();
  write_trace((dir / "t.json").string(), a);
  const Trace r = read_trace((dir / "t.json").string());
  EXPECT_EQ(r.moves.size(), a.moves.size());
  EXPECT_EQ(r.best_move, a.best_move);
  EXPECT_EQ(r.moves[17].action, a.moves[17].action);
  EXPECT_NEAR(r.moves[17].score.s, a.moves[17].score.s, 1e-6f);
  EXPECT_EQ(r.moves[17].state, a.moves[17].state);
  EXPECT_EQ(r.visible, a.visible);
  EXPECT_EQ(r.f1, a.f1);
  EXPECT_EQ(r.f2, a.f2);
  EXPECT_EQ(r.init.method, a.init.method);
  EXPECT_LT((r.best.pose.rotation - a.best.pose.rotation).norm(), 1e-5f);
  test::write_text(dir / "bad.json", R"({"format": "shr-trace", "version": 1, "sample": 3})");
  EXPECT_EQ(test::error_message([&] { read_trace((dir / "bad.json").string()); }),
            (dir / "bad.json").string() + ": field 'sample' is a number, not a string");
}

// Maps blurred once for an image serve every registration of it: the same trace as when
// refine blurs them itself; maps blurred otherwise than the parameters say are refused.
TEST_F(Refinement, TakesTheImagesMapsBlurredOnce) {
  const Sample s = sample(5, 2);
  const RegistrationModel m = registration_model(s);
  RefinementParams p;
  p.iterations = 1;
  p.steps = 6;
  GreedyPolicy greedy;
  const Trace own = refine({s, m, visibility_}, greedy, p);
  const ScoreMaps maps = ScoreMaps::from(s, p.blur);
  RegistrationInput in{s, m, visibility_};
  in.maps = &maps;
  const Trace shared = refine(in, greedy, p);
  ASSERT_EQ(shared.moves.size(), own.moves.size());
  for (size_t i = 0; i < own.moves.size(); ++i) {
    EXPECT_EQ(shared.moves[i].action, own.moves[i].action);
    EXPECT_EQ(shared.moves[i].score.s, own.moves[i].score.s);
    EXPECT_EQ(shared.moves[i].state, own.moves[i].state);
  }
  const ScoreMaps sharper = ScoreMaps::from(s, 0.5f);
  in.maps = &sharper;
  EXPECT_EQ(test::error_message([&] { refine(in, greedy, p); }),
            "refinement: the maps were blurred with sigma 0.500000, the parameters say 1.500000");
}

// What-if scoring: SPs and detections at the true FPs recover the true pose and its score;
// a visibility decision flipped moves that FP between s1 and s2; too few points: invalid.
TEST_F(Refinement, ScoresAHypothesisAsTheRefinementDoes) {
  const Sample s = sample(6, 0, 0.0f);
  const RegistrationModel m = registration_model(s);
  const ScoreMaps maps = ScoreMaps::from(s);
  const std::vector<int> sp_fps = default_sp_fps();
  const Eigen::Matrix2Xf truth = s.truth->fps;
  Eigen::Matrix2Xf sps(2, 3);
  for (int j = 0; j < 3; ++j) sps.col(j) = truth.col(sp_fps[static_cast<size_t>(j)]);
  std::array<bool, kNumFPs> all;
  all.fill(true);
  const ScoredPose p = score_hypothesis(m, maps, {sp_fps, sps, truth, all, all});
  ASSERT_TRUE(p.valid);
  const WeakPerspective& true_pose = s.truth->pose->camera;
  EXPECT_LT((project_hypothesis(m, p.pose).fps - truth).cwiseAbs().maxCoeff(), 1e-2f);
  EXPECT_NEAR(p.pose.scale, true_pose.scale, 1e-4f * true_pose.scale);
  const AlignmentScore at_truth = alignment_score(maps, project_hypothesis(m, true_pose), all);
  EXPECT_NEAR(p.score.s, at_truth.s, 1e-4f);
  EXPECT_EQ(p.score.s2, 0.0f) << "no FP is judged occluded";

  std::array<bool, kNumFPs> nose_hidden = all;
  nose_hidden[13] = false;
  const ScoredPose q = score_hypothesis(m, maps, {sp_fps, sps, truth, nose_hidden, nose_hidden});
  const float nose = sample_bilinear(maps.fp.maps[13],
                                     maps.fp.to_map(project_hypothesis(m, q.pose).fps.col(13)));
  EXPECT_NEAR(q.score.s2, nose, 1e-5f) << "s2 is the one occluded FP's value";
  EXPECT_NEAR(q.score.s1 * 18 + nose, p.score.s1 * 19, 2e-3f);

  std::array<bool, kNumFPs> none{};
  const std::vector<int> no_sps;
  const ScoredPose invalid = score_hypothesis(m, maps, {no_sps, Eigen::Matrix2Xf(2, 0), truth, none, all});
  EXPECT_FALSE(invalid.valid);
  EXPECT_EQ(invalid.score.s, -std::numeric_limits<float>::infinity());
}

TEST_F(Refinement, RejectsBadInput) {
  const Sample s = sample(4, 0);
  const RegistrationModel m = registration_model(s);
  GreedyPolicy greedy;
  RefinementParams p;
  p.steps = 0;
  EXPECT_THROW(refine({s, m, visibility_}, greedy, p), std::invalid_argument);
  p = RefinementParams{};
  p.sp_fps = {25};
  EXPECT_THROW(refine({s, m, visibility_}, greedy, p), std::invalid_argument);
  Sample no_maps = s;
  no_maps.fp_maps.reset();
  EXPECT_THROW(refine({no_maps, m, visibility_}, greedy), std::invalid_argument);
  Sample nan_maps = s;
  nan_maps.fp_maps->maps[3].at<float>(2, 2) = std::nanf("");
  EXPECT_THROW(refine({nan_maps, m, visibility_}, greedy), std::invalid_argument);
}

// The command line's and the Python module's one check: each parameter outside its range is
// named with the range, NaN and infinity included, before anything is allocated.
TEST(RefinementParams, EachParameterOutsideItsRangeIsNamedWithTheRange) {
  const auto error = [](const std::function<void(RefinementParams&)>& edit) {
    RefinementParams p;
    edit(p);
    return test::error_message([&] { validate(p); });
  };
  EXPECT_EQ(error([](RefinementParams&) {}), "(no error)");
  EXPECT_EQ(error([](RefinementParams& p) { p.iterations = 10000; }),
            "iterations (T2) is 10000; it must be 1 to 100");
  EXPECT_EQ(error([](RefinementParams& p) { p.iterations = 1000000000; }),
            "iterations (T2) is 1000000000; it must be 1 to 100");
  EXPECT_EQ(error([](RefinementParams& p) { p.steps = 1001; }),
            "steps (T1) is 1001; it must be 1 to 1000");
  EXPECT_EQ(error([](RefinementParams& p) { p.step_fraction = INFINITY; }),
            "step (epsilon2) is inf; it must be 0.0001 to 0.5");
  EXPECT_EQ(error([](RefinementParams& p) { p.blur = -1; }), "blur is -1; it must be 0 to 20");
  EXPECT_EQ(error([](RefinementParams& p) { p.blur = 1e9f; }), "blur is 1e+09; it must be 0 to 20");
  EXPECT_EQ(error([](RefinementParams& p) { p.weights.lambda2 = NAN; }),
            "lambda2 (weights) is nan; it must be 0 to 1");
  EXPECT_EQ(error([](RefinementParams& p) { p.peak.sigma = 0; }), "peak sigma is 0; it must be 0.05 to 10");
  EXPECT_EQ(error([](RefinementParams& p) { p.peak.sigma = NAN; }), "peak sigma is nan; it must be 0.05 to 10");
  EXPECT_EQ(error([](RefinementParams& p) {
              p.sp_fps = {6, 19};
            }),
            "sps: 19 is not an FP (0 to 18)");
  EXPECT_EQ(error([](RefinementParams& p) { p.sp_fps = {6, 6}; }), "sps: FP 6 is named twice");
  EXPECT_EQ(error([](RefinementParams& p) { p.sp_fps.clear(); }),
            "sps: there must be at least one SP");
  EXPECT_EQ(error([](RefinementParams& p) {
              p.sp_fps = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
              p.steps = 1000, p.iterations = 100;
            }),
            "sps x steps x iterations make 1200000 moves; at most 1000000 are recorded");
}

// Too few FPs judged visible to fit FP(Vis) or any SP hypothesis: FP(All) answers for both,
// says so, and the trace keeps it; nothing is -inf. Before, the registration aborted.
TEST_F(Refinement, FallsBackToFpAllWhenTooFewFPsAreJudgedVisible) {
  const Sample s = sample(5, 0, 0.25f);
  const RegistrationModel m = registration_model(s);
  VisibilityModel all_occluded = visibility_;
  all_occluded.zeta.fill(0.0f);  // any likelihood ratio is above it
  GreedyPolicy greedy;
  const Trace t = refine({s, m, all_occluded}, greedy);
  EXPECT_EQ(std::count(t.visible.begin(), t.visible.end(), true), 0);
  ASSERT_TRUE(t.fp_all.valid);
  EXPECT_FALSE(t.fp_all.fallback);
  for (const ScoredPose* p : {&t.fp_vis, &t.initial, &t.best}) {
    EXPECT_TRUE(p->valid && p->fallback);
    EXPECT_EQ(p->pose.matrix(), t.fp_all.pose.matrix());
    EXPECT_EQ(p->score.s, t.fp_all.score.s);
    EXPECT_TRUE(std::isfinite(p->score.s));
  }
  EXPECT_TRUE(t.moves.empty());
  EXPECT_EQ(t.best_move, -1);
  const auto path = test::scratch_dir() / "fallback.trace.json";
  write_trace(path.string(), t);
  const Trace r = read_trace(path.string());
  EXPECT_TRUE(r.best.fallback && r.fp_vis.fallback && !r.fp_all.fallback);
  // With the shipped model the same face registers as usual, and says it did not fall back.
  const Trace usual = refine({s, m, visibility_}, greedy);
  EXPECT_FALSE(usual.best.fallback || usual.fp_vis.fallback);
  EXPECT_EQ(usual.moves.size(), 360u);
}

// The visible FPs and the SPs nearly on one line in the model: FP(Vis), the head pose of the
// visible FPs and every SP hypothesis are degenerate. Each is skipped and says so, FP(All)
// answers, the registration returns and the face is counted as a fallback. Before, the
// registration aborted with the fit's error, naming no sample.
TEST_F(Refinement, SkipsDegenerateHypothesesAndFallsBackToFpAll) {
  const Sample s = sample(5, 0, 0.25f);
  RegistrationModel m = registration_model(s);
  const std::array<int, 5> on_line{6, 11, 18, 13, 16};  // the SPs' FPs, then two more
  const Eigen::Vector3f from = m.fps.col(6), along = m.fps.col(18) - m.fps.col(6);
  for (size_t i = 0; i < on_line.size(); ++i) {
    const float off = 1e-5f * static_cast<float>(i % 2);  // nearly: 10 nm off the line
    m.fps.col(on_line[i]) = from + (0.25f * static_cast<float>(i)) * along + Eigen::Vector3f(off, 0, 0);
  }
  VisibilityModel only_on_line = visibility_;
  only_on_line.zeta.fill(0.0f);  // any likelihood ratio is above it: occluded
  for (int k : on_line) only_on_line.zeta[k] = 1e30f;  // above any ratio: visible
  GreedyPolicy greedy;
  const Trace t = refine({s, m, only_on_line}, greedy);
  EXPECT_EQ(std::count(t.visible.begin(), t.visible.end(), true), 5);
  ASSERT_TRUE(t.fp_all.valid);
  EXPECT_FALSE(t.fp_all.fallback || t.fp_all.degenerate);
  for (const ScoredPose* p : {&t.fp_vis, &t.initial, &t.best}) {
    EXPECT_TRUE(p->valid && p->fallback && p->degenerate);
    EXPECT_EQ(p->score.s, t.fp_all.score.s);
  }
  EXPECT_EQ(t.init.method, "reprojection of all detections");
  EXPECT_TRUE(t.moves.empty());
  EXPECT_EQ(summarise({evaluate(s, m, t)}).fallbacks, 1);
  const auto path = test::scratch_dir() / "degenerate.trace.json";
  write_trace(path.string(), t);
  const Trace r = read_trace(path.string());
  EXPECT_TRUE(r.fp_vis.degenerate && r.best.degenerate && !r.fp_all.degenerate);
}

// A move whose hypothesis could not be fitted is recorded as skipped: no pose, s and reward
// -inf, which JSON cannot hold; the trace says so and reads back the same, and its NRME is
// unknown rather than the NRME of a pose never fitted.
TEST_F(Refinement, ASkippedMoveSurvivesTheTracesRoundTrip) {
  const Sample s = sample(3, 1);
  const RegistrationModel m = registration_model(s);
  GreedyPolicy greedy;
  RefinementParams p;
  p.iterations = 1;
  p.steps = 2;
  Trace t = refine({s, m, visibility_}, greedy, p);
  ASSERT_EQ(t.moves.size(), 6u);
  Move& skipped = t.moves[4];
  skipped.skipped = true;
  skipped.pose = {};
  skipped.score.s = skipped.reward = -std::numeric_limits<float>::infinity();
  const auto path = test::scratch_dir() / "skipped.trace.json";
  write_trace(path.string(), t);
  const Trace r = read_trace(path.string());
  ASSERT_EQ(r.moves.size(), 6u);
  EXPECT_TRUE(r.moves[4].skipped);
  EXPECT_EQ(r.moves[4].score.s, -std::numeric_limits<float>::infinity());
  EXPECT_EQ(r.moves[4].reward, -std::numeric_limits<float>::infinity());
  EXPECT_EQ(r.moves[4].sp_positions, t.moves[4].sp_positions);
  EXPECT_FALSE(r.moves[3].skipped);
  EXPECT_NEAR(r.moves[3].score.s, t.moves[3].score.s, 1e-6f);
  const Evaluation e = evaluate(s, m, r);
  ASSERT_EQ(e.move_nrme.size(), 6u);
  EXPECT_TRUE(std::isnan(e.move_nrme[4]));
  EXPECT_TRUE(std::isfinite(e.move_nrme[3]));
}

}  // namespace
}  // namespace shr
