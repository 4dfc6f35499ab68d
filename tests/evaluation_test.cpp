#include "shr/evaluation/evaluation.h"

#include <gtest/gtest.h>

#include "shr/evaluation/metrics.h"
#include "short_registration.h"

namespace shr {
namespace {

class Evaluate : public test::ShortRegistration {};

// A trace built by hand: every hypothesis at the true pose but FP(All), moved by 0.05 ω.
TEST_F(Evaluate, ErrorsAreOfEachHypothesisAgainstTheTruth) {
  const WeakPerspective truth = sample_.truth->pose->camera;
  Trace t = trace_;
  t.fp_all.pose = t.fp_vis.pose = t.initial.pose = t.best.pose = truth;
  t.fp_all.pose.translation.x() += 0.05f * sample_.omega();
  for (Move& m : t.moves) m.pose = truth;
  t.moves.back().pose.translation.y() += 0.1f * sample_.omega();
  const Evaluation e = evaluate(sample_, *model_, t);
  ASSERT_TRUE(e.fp_all.nrme && e.fp_vis.nrme && e.initial.nrme && e.best.nrme);
  EXPECT_NEAR(*e.fp_all.nrme, 0.05f, 1e-4f);
  EXPECT_NEAR(*e.fp_all.nme, 0.05f, 1e-4f);
  EXPECT_NEAR(*e.best.nrme, 0.0f, 1e-5f);
  ASSERT_EQ(e.move_nrme.size(), t.moves.size());
  EXPECT_NEAR(e.move_nrme.front(), 0.0f, 1e-5f);
  EXPECT_NEAR(e.move_nrme.back(), 0.1f, 1e-4f);
  EXPECT_EQ(e.best.s, t.best.score.s);
  EXPECT_EQ(e.fp_vis.s, t.fp_vis.score.s);
}

TEST_F(Evaluate, VisibilityErrorsCountDecisionsThatDisagreeWithTheTruth) {
  Trace t = trace_;
  for (int k = 0; k < kNumFPs; ++k) t.visible[k] = sample_.truth->fp_visibility->visible(k);
  EXPECT_EQ(evaluate(sample_, *model_, t).visibility_errors, 0);
  t.visible[2] = !t.visible[2], t.visible[7] = !t.visible[7];
  const Evaluation e = evaluate(sample_, *model_, t);
  EXPECT_EQ(e.visibility_errors, 2);
  for (int k = 0; k < kNumFPs; ++k)
    EXPECT_EQ(e.occluded[k], !sample_.truth->fp_visibility->visible(k)) << "FP " << k;
  EXPECT_GT(e.occlusion, 0.1f);
  EXPECT_LT(e.occlusion, 0.2f) << "the 16 % patch";
}

// Table 2: FP-net's detections where judged visible, the registered projection elsewhere.
TEST_F(Evaluate, LandmarkErrorsAreFpNetsAndFpNetPlusShrs) {
  Trace t = trace_;
  t.best.pose = sample_.truth->pose->camera;
  t.visible.fill(true);
  Evaluation e = evaluate(sample_, *model_, t);
  ASSERT_EQ(e.fp_net_errors.size(), kNumFPs);
  EXPECT_TRUE(e.shr_errors.isApprox(e.fp_net_errors)) << "all visible: FP-net's own";
  t.visible[5] = false;
  e = evaluate(sample_, *model_, t);
  const float projected = (t.best.pose.project(model_->fps).col(5) - sample_.truth->fps.col(5)).norm();
  EXPECT_NEAR(e.shr_errors[5], projected / sample_.omega(), 1e-6f);
  EXPECT_EQ(e.shr_errors[4], e.fp_net_errors[4]);
}

TEST_F(Evaluate, WithoutATruePoseThereAreScoresAndLandmarkErrorsOnly) {
  Sample photo = sample_;
  photo.truth->pose.reset();
  const Evaluation e = evaluate(photo, *model_, trace_);
  EXPECT_FALSE(e.best.nrme);
  ASSERT_TRUE(e.fp_all.nme) << "the projected FPs need true FPs only";
  EXPECT_FLOAT_EQ(*e.fp_all.nme, evaluate(sample_, *model_, trace_).fp_all.nme.value());
  EXPECT_TRUE(e.move_nrme.empty());
  EXPECT_EQ(e.best.s, trace_.best.score.s);
  EXPECT_EQ(e.fp_net_errors.size(), kNumFPs) << "the landmarks are still known";
  photo.truth.reset();
  const Evaluation none = evaluate(photo, *model_, trace_);
  EXPECT_FALSE(none.visibility_errors);
  EXPECT_FALSE(none.best.nme);
  EXPECT_EQ(none.fp_net_errors.size(), 0);
  EXPECT_EQ(none.occlusion, 0.0f);
}

TEST_F(Evaluate, AnInvalidBaselineHasNoErrors) {
  Trace t = trace_;
  t.fp_all.valid = false;
  const Evaluation e = evaluate(sample_, *model_, t);
  EXPECT_FALSE(e.fp_all.valid);
  EXPECT_FALSE(e.fp_all.nrme);
  EXPECT_TRUE(e.fp_vis.nrme);
}

}  // namespace
}  // namespace shr
