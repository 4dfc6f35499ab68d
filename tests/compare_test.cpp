// Comparing the shown hypothesis with another of the same sample: which one is compared, its
// figures, and the overlay (its mesh and FPs in their own colour, the residuals as arrows).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <opencv2/core.hpp>

#include "shr/evaluation/metrics.h"
#include "shr/ui/compare.h"
#include "shr/ui/headless.h"
#include "shr/ui/overlay_renderer.h"
#include "ui_test_support.h"

namespace shr {
namespace {

using ui::CompareWith;

TEST(CompareNames, RoundTrip) {
  for (int i = 0; i < ui::kCompareWiths; ++i) {
    const auto with = static_cast<CompareWith>(i);
    EXPECT_EQ(ui::compare_from_name(ui::compare_name(with)), with);
  }
  EXPECT_FALSE(ui::compare_from_name("sideways"));
}

class Compare : public test::DefaultScene {
 protected:
  const ui::Registration& r() const { return *scene_.registration; }
  cv::Mat render(const ui::ViewState& v, int w = 640, int h = 480) {
    const ui::HeadlessFrame f = ui::render_headless(*source_, v, w, h);
    EXPECT_EQ(f.error, "");
    return f.image;
  }
};

TEST_F(Compare, ComparedMovesAreThePreviousMoveOrAReferenceHypothesis) {
  EXPECT_EQ(ui::compared_move(r(), 10, CompareWith::PreviousMove), 9);
  EXPECT_EQ(ui::compared_move(r(), 0, CompareWith::PreviousMove), ui::kMoveInitial);
  EXPECT_FALSE(ui::compared_move(r(), ui::kMoveInitial, CompareWith::PreviousMove));
  EXPECT_EQ(ui::compared_move(r(), 10, CompareWith::FpAll), ui::kMoveFpAll);
  EXPECT_EQ(ui::compared_move(r(), 10, CompareWith::FpVis), ui::kMoveFpVis);
  EXPECT_EQ(ui::compared_move(r(), 10, CompareWith::Initial), ui::kMoveInitial);
  EXPECT_EQ(ui::compared_move(r(), 10, CompareWith::Best), r().trace.best_move);
  EXPECT_FALSE(ui::compared_move(r(), 10, CompareWith::None));
  EXPECT_FALSE(ui::compared_move(r(), 10, CompareWith::OtherPolicy)) << "another registration";
  EXPECT_EQ(ui::comparison_label({CompareWith::PreviousMove}, 9), "move 10");
  EXPECT_EQ(ui::comparison_label({CompareWith::FpVis}, ui::kMoveFpVis), "FP(Vis)");
  EXPECT_EQ(ui::comparison_label({CompareWith::OtherPolicy, PolicyKind::Greedy}, 41), "greedy, move 42");
}

// Known answers: a hypothesis on the true FPs has NME 0, one 10 pixels off has 10 / ω; at the
// true pose, NRME is (nearly) 0.
TEST_F(Compare, ErrorsAreAgainstTheTruth) {
  ui::HypothesisOverlay h = ui::hypothesis_at(r(), ui::kMoveInitial);
  h.pose = scene_.sample.truth->pose->camera;
  h.projected.fps = scene_.sample.truth->fps;
  h.score.s = 0.5f;
  ui::HypothesisErrors e = ui::hypothesis_errors(h, scene_.sample, r());
  EXPECT_EQ(e.s, 0.5f);
  ASSERT_TRUE(e.nme && e.nrme);
  EXPECT_NEAR(*e.nme, 0.0f, 1e-6f);
  EXPECT_LT(*e.nrme, 2e-3f);
  h.projected.fps.row(0).array() += 10.0f;
  e = ui::hypothesis_errors(h, scene_.sample, r());
  EXPECT_NEAR(*e.nme, 10.0f / scene_.sample.omega(), 1e-5f);
  h.valid = false;
  EXPECT_FALSE(ui::hypothesis_errors(h, scene_.sample, r()).nme) << "no pose, no errors";
}

TEST_F(Compare, TheComparedHypothesisIsDrawnInItsColourOnlyWhenAskedFor) {
  ui::ViewState v = test::bare_view();
  v.nav.move = 0;
  v.compare.with = CompareWith::FpAll;
  EXPECT_GT(cv::countNonZero(test::pixels_of(render(v), ui::kCompareColor)), 500);
  v.compare.with = CompareWith::None;
  EXPECT_EQ(cv::countNonZero(test::pixels_of(render(v), ui::kCompareColor)), 0);
  v.compare.with = CompareWith::PreviousMove;
  v.nav.move = ui::kMoveInitial;  // nothing comes before it
  EXPECT_EQ(cv::countNonZero(test::pixels_of(render(v), ui::kCompareColor)), 0);
}

// The residual of the FP farthest from the truth: an arrow whose middle is drawn.
TEST_F(Compare, ResidualsAreArrowsFromTheHypothesisToTheTruth) {
  ui::ViewState v = test::bare_view();
  v.nav.move = ui::kMoveFpAll;  // FP(All) is off on the occluded FPs
  const ui::HypothesisOverlay h = ui::hypothesis_at(r(), ui::kMoveFpAll);
  const Eigen::Matrix2Xf& truth = scene_.sample.truth->fps;
  Eigen::Index worst = 0;
  (h.projected.fps - truth).colwise().norm().maxCoeff(&worst);
  const Eigen::Vector2f middle = 0.5f * (h.projected.fps.col(worst) + truth.col(worst));
  const Eigen::Vector3f p = ui::image_to_framebuffer(scene_.sample.image.size(), v, 640, 480) *
                            middle.homogeneous();
  const cv::Rect around(static_cast<int>(p.x()) - 2, static_cast<int>(p.y()) - 2, 5, 5);
  v.layers.residuals = true;
  EXPECT_GT(cv::countNonZero(test::pixels_of(render(v), ui::kHypothesisFpColor)(around)), 0);
  v.layers.residuals = false;
  EXPECT_EQ(cv::countNonZero(test::pixels_of(render(v), ui::kHypothesisFpColor)(around)), 0);
}

TEST_F(Compare, AnotherPolicysRegistrationIsComparedAtTheSameMove) {
  ui::ViewState v = test::bare_view();
  v.nav.move = 100;
  v.compare = {CompareWith::OtherPolicy, PolicyKind::Greedy};
  const cv::Mat greedy = render(v);
  EXPECT_GT(cv::countNonZero(test::pixels_of(greedy, ui::kCompareColor)), 500);
  v.compare.policy = PolicyKind::Random;
  EXPECT_GT(cv::norm(render(v), greedy, cv::NORM_L1), 0.0) << "another registration";
}

}  // namespace
}  // namespace shr
