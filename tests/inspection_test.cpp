// What the viewer inspects, computed by core: the samples behind τ and s3 of the shown
// hypothesis, what-ifs (SPs moved, visibility decisions flipped), and picking landmarks.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "shr/ui/commands.h"
#include "shr/ui/sample_source.h"
#include "ui_test_support.h"

namespace shr {
namespace {

class Inspection : public test::DefaultScene {
 protected:
  const ui::Registration& r() const { return *scene_.registration; }
};

// The τ the viewer shows for move m is the τ the policy was given before move m + 1.
TEST_F(Inspection, ShownDescriptorIsWhatThePolicySawNext) {
  const Trace& t = r().trace;
  for (int m : {0, 17, 150, 358}) {
    ASSERT_EQ(t.moves[m + 1].step, t.moves[m].step + 1) << "both in one SP run";
    const ui::HypothesisOverlay h = ui::hypothesis_at(r(), m);
    const Eigen::VectorXf& tau = t.moves[m + 1].state;
    for (int k = 0; k < kNumFPs; ++k)
      EXPECT_EQ(h.state.fps[k].bits, tau.segment(k * kFpDescriptorBits, kFpDescriptorBits)) << k;
    for (int k = 0; k < kNumNFPs; ++k) {
      EXPECT_EQ(h.state.nfps[k].bits,
                tau.segment(kNumFPs * kFpDescriptorBits + k * kNfpDescriptorBits, kNfpDescriptorBits))
          << k;
    }
  }
  // The initial hypothesis's τ is the first move's state.
  const ui::HypothesisOverlay initial = ui::hypothesis_at(r(), ui::kMoveInitial);
  EXPECT_EQ(initial.state.fps[13].bits, t.moves[0].state.segment(13 * kFpDescriptorBits, kFpDescriptorBits));
  // Θ1 runs along the 17 contour NFPs, Θ2 along the 4 nose-ridge ones.
  const ui::HypothesisOverlay h = ui::hypothesis_at(r(), 40);
  EXPECT_TRUE(h.lines[0].points.col(0).isApprox(h.projected.nfps.col(0), 1e-3f));
  EXPECT_TRUE(h.lines[0].points.rightCols(1).isApprox(h.projected.nfps.col(16), 1e-3f));
  EXPECT_TRUE(h.lines[1].points.rightCols(1).isApprox(h.projected.nfps.col(20), 1e-3f));
  EXPECT_EQ(h.patterns.cols(), 4 * kNumFPs);
}

TEST_F(Inspection, AWhatIfOfAMoveUnchangedIsThatMove) {
  const int m = 75;
  const ui::WhatIf w = ui::what_if_from(r(), m);
  EXPECT_EQ(w.from_move, m);
  const ui::HypothesisOverlay h = ui::what_if_at(r(), scene_.sample, w);
  ASSERT_TRUE(h.valid);
  EXPECT_NEAR(h.score.s, r().trace.moves[m].score.s, 1e-6f);
  ASSERT_TRUE(h.nrme);
  EXPECT_NEAR(*h.nrme, r().figures.move_nrme[m], 1e-6f);
}

TEST_F(Inspection, DraggingAnSpRefitsThePose) {
  const Trace& t = r().trace;
  ui::WhatIf w = ui::what_if_from(r(), ui::kMoveInitial);
  // The chin SP onto the true chin, then far below it.
  const int chin_sp = 2;
  ASSERT_EQ(t.sp_fps[chin_sp], 18);
  w.sps.col(chin_sp) = scene_.sample.truth->fps.col(18);
  const ui::HypothesisOverlay on = ui::what_if_at(r(), scene_.sample, w);
  w.sps.col(chin_sp) += Eigen::Vector2f(0, 0.3f * scene_.sample.omega());
  const ui::HypothesisOverlay off = ui::what_if_at(r(), scene_.sample, w);
  ASSERT_TRUE(on.valid && off.valid && on.nrme && off.nrme);
  EXPECT_LT(*on.nrme, *off.nrme);
  EXPECT_GT(on.score.s, off.score.s) << "the score falls when the model leaves the maps";
  EXPECT_GT(off.projected.fps(1, 18), on.projected.fps(1, 18)) << "the chin follows the SP";
  EXPECT_EQ(off.sps, w.sps);
}

TEST_F(Inspection, FlippingAVisibilityDecisionMovesThatFpBetweenS1AndS2) {
  ui::WhatIf w = ui::what_if_from(r(), ui::kMoveInitial);
  int k = 0;
  while (k < kNumFPs && (!w.visible[k] || k == 6 || k == 11 || k == 18)) ++k;
  ASSERT_LT(k, kNumFPs) << "a visible FP that is no SP";
  const ui::HypothesisOverlay before = ui::what_if_at(r(), scene_.sample, w);
  w.visible[k] = false;
  const ui::HypothesisOverlay after = ui::what_if_at(r(), scene_.sample, w);
  EXPECT_FALSE(after.visible[k]);
  EXPECT_FALSE(after.state.fps[k].used);
  EXPECT_EQ(after.state.fps[k].bits.sum(), 0.0f);
  EXPECT_NE(after.score.s2, before.score.s2);
  // With every FP judged occluded only the 3 SPs are left: too few for a pose.
  w.visible.fill(false);
  const ui::HypothesisOverlay none = ui::what_if_at(r(), scene_.sample, w);
  EXPECT_FALSE(none.valid);
  EXPECT_FALSE(none.nrme);
}

TEST_F(Inspection, PicksTheLandmarkAndSpUnderTheCursor) {
  const ui::HypothesisOverlay h = ui::hypothesis_at(r(), 10);
  const Eigen::Vector2f nose = h.projected.fps.col(13);
  const auto at_nose = ui::nearest_landmark(h, nose + Eigen::Vector2f(0.5f, -0.5f), 3);
  ASSERT_TRUE(at_nose);
  EXPECT_TRUE(at_nose->fp);
  EXPECT_EQ(at_nose->index, 13);
  const auto at_jaw = ui::nearest_landmark(h, h.projected.nfps.col(3), 0.5f);
  ASSERT_TRUE(at_jaw);
  EXPECT_FALSE(at_jaw->fp);
  EXPECT_EQ(at_jaw->index, 3);
  EXPECT_FALSE(ui::nearest_landmark(h, Eigen::Vector2f(-500, -500), 3));
  EXPECT_EQ(ui::nearest_sp(h, h.sps.col(1) + Eigen::Vector2f(1, 0), 2), 1);
  EXPECT_EQ(ui::nearest_sp(h, h.sps.col(1) + Eigen::Vector2f(5, 0), 2), -1);
}

TEST_F(Inspection, BlurredMapsAreTheOnesTheScoreSamples) {
  const ui::MapView raw = ui::select_map(scene_, ui::MapLayer::Fp, 13, false);
  const ui::MapView blurred = ui::select_map(scene_, ui::MapLayer::Fp, 13, true);
  EXPECT_EQ(cv::norm(blurred.values, r().maps.fp.maps[13], cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(blurred.values, raw.values, cv::NORM_INF), 0.0);
  double raw_max = 0, blurred_max = 0;
  cv::minMaxLoc(raw.values, nullptr, &raw_max);
  cv::minMaxLoc(blurred.values, nullptr, &blurred_max);
  EXPECT_LT(blurred_max, raw_max) << "blurring lowers a peak";
  EXPECT_NE(blurred.label.find("blurred"), std::string::npos);
  EXPECT_EQ(cv::norm(ui::select_map(scene_, ui::MapLayer::NfpSum, 0, true).values, r().maps.nfp_sum,
                     cv::NORM_INF),
            0.0);
  // The score never blurs one NFP's map: that layer stays as detected.
  EXPECT_EQ(cv::norm(ui::select_map(scene_, ui::MapLayer::Nfp, 3, true).values,
                     scene_.sample.nfp_maps->maps[3], cv::NORM_INF),
            0.0);
  // Without a registration there is nothing blurred: the detected maps.
  ui::Scene bare;
  bare.sample = scene_.sample;
  EXPECT_EQ(cv::norm(ui::select_map(bare, ui::MapLayer::Fp, 13, true).values, raw.values, cv::NORM_INF), 0.0);
}

TEST(LandmarkNames, ParseWhatTheCommandLineTakes) {
  const auto fp = ui::landmark_from_name("fp:13");
  ASSERT_TRUE(fp);
  EXPECT_TRUE(fp->fp);
  EXPECT_EQ(fp->index, 13);
  EXPECT_EQ(ui::landmark_name(*fp), "fp:13");
  EXPECT_EQ(ui::landmark_label(*fp), "FP 13 nose_tip");
  EXPECT_EQ(ui::landmark_from_name("nfp:20")->index, 20);
  for (const char* bad : {"fp:19", "nfp:21", "fp:", "fp:-1", "eye:2", "13", "fp:1x", "fp:99999"})
    EXPECT_FALSE(ui::landmark_from_name(bad)) << bad;
}

TEST(Commands, InspectionLayersToggleAndWhatIfDrops) {
  ui::Scene s;
  ui::ViewState v;
  apply(ui::Command::ToggleDescriptors, v, s);
  apply(ui::Command::ToggleSamplingLines, v, s);
  apply(ui::Command::ToggleRetrieval, v, s);
  EXPECT_TRUE(v.layers.descriptors && v.layers.sampling_lines && v.layers.retrieval);
  v.nav.what_if = ui::WhatIf{};
  apply(ui::Command::ClearWhatIf, v, s);
  EXPECT_FALSE(v.nav.what_if);
}

}  // namespace
}  // namespace shr
