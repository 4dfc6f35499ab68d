// Every move explained: the moved SP and its arrow, the hypothesis before the move and the
// four alternatives (core's), FP-net's detections with the visibility decisions, and the
// hypothesis's outlined markers, each drawn where core put it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "shr/ui/headless.h"
#include "shr/ui/overlay_renderer.h"
#include "ui_test_support.h"

namespace shr {
namespace {

class MoveExplanation : public test::DefaultScene {
 protected:
  // A frame with only the layers a test looks at (no panels, image, mesh or truth).
  static ui::ViewState bare(int move) {
    ui::ViewState v;
    v.layers.panels = v.layers.image = v.layers.mesh = v.layers.landmarks = false;
    v.layers.occluders = v.layers.sps = false;
    v.nav.move = move;
    return v;
  }
  cv::Mat render(const ui::ViewState& view) { return ui::render_headless(*source_, view, kW, kH).image; }
  Eigen::Vector2f to_framebuffer(const ui::ViewState& view, const Eigen::Vector2f& p) const {
    return (ui::image_to_framebuffer(scene_.sample.image.size(), view, kW, kH) * p.homogeneous())
        .hnormalized();
  }
  static cv::Vec3b at(const cv::Mat& frame, const Eigen::Vector2f& p) {
    return frame.at<cv::Vec3b>(static_cast<int>(std::lround(p.y())), static_cast<int>(std::lround(p.x())));
  }
  static bool is(const cv::Vec3b& c, const std::array<float, 3>& rgb, int tolerance = 4) {
    for (int i = 0; i < 3; ++i)
      if (std::abs(c[i] - 255.0f * rgb[static_cast<size_t>(i)]) > tolerance) return false;
    return true;
  }
  static constexpr int kW = 800, kH = 600;
};

// A move's explanation is against the hypothesis the previous move left (within a run) or
// the run's start (its first move, whose reward is against that too).
TEST_F(MoveExplanation, DeltaSIsAgainstTheHypothesisBeforeTheMove) {
  const ui::Registration& r = *scene_.registration;
  const Trace& t = r.trace;
  const ScoreWeights& w = r.params.weights;
  for (const int i : {149, 100, 37}) {
    const Move& m = t.moves[static_cast<size_t>(i)];
    ASSERT_GT(m.step, 1);
    const ui::HypothesisOverlay h = ui::hypothesis_at(r, i);
    ASSERT_TRUE(h.move);
    EXPECT_EQ(h.move->sp, m.sp);
    EXPECT_EQ(h.move->chosen, m.action);
    EXPECT_TRUE(h.move->from.isApprox(t.moves[static_cast<size_t>(i - 1)].sp_positions.col(m.sp), 1e-5f));
    const AlignmentScore& before = h.move->alternatives.before.score;
    const AlignmentScore& previous = t.moves[static_cast<size_t>(i - 1)].score;
    EXPECT_NEAR(before.s, previous.s, 1e-5f) << "move " << i;
    EXPECT_NEAR(before.s1, previous.s1, 1e-5f);
    EXPECT_NEAR(before.s3, previous.s3, 1e-5f);
    EXPECT_NEAR(h.move->alternatives.after[static_cast<size_t>(m.action)].score.s, m.score.s, 1e-5f);
    // Δs is the weighted sum of Δs1, Δs2, Δs3.
    const float ds = h.score.s - before.s;
    EXPECT_NEAR(ds, w.lambda1 * (h.score.s1 - before.s1) + w.lambda2 * (h.score.s2 - before.s2) +
                        w.lambda3 * (h.score.s3 - before.s3), 1e-5f);
  }
  const Move& first = t.moves[30];
  ASSERT_EQ(first.step, 1);
  const ui::HypothesisOverlay h = ui::hypothesis_at(r, 30);
  EXPECT_NEAR(h.score.s - h.move->alternatives.before.score.s, first.reward, 1e-5f);
  EXPECT_FALSE(ui::hypothesis_at(r, ui::kMoveInitial).move) << "no move before the first";
}

// The layer draws each detection where FP-net put it, green where the decision agrees with
// the truth and red where not; nothing else changes.
TEST_F(MoveExplanation, DetectionsAreDrawnWhereFpNetPutThemColouredByTheTruth) {
  const Trace& t = scene_.registration->trace;
  const Evaluation& e = scene_.registration->figures;
  ASSERT_TRUE(e.visibility_decisions);
  ui::ViewState view = bare(ui::kMoveInitial);
  const cv::Mat without = render(view);
  view.layers.detections = true;
  const cv::Mat with = render(view);
  int right = 0, wrong = 0, changed_far = 0;
  for (int k = 0; k < kNumFPs; ++k) {
    const cv::Vec3b c = at(with, to_framebuffer(view, t.detected_fps.col(k)));
    const bool agrees = t.visible[k] != e.occluded[k];
    right += agrees && is(c, ui::kDecisionRightColor);
    wrong += !agrees && is(c, ui::kDecisionWrongColor);
  }
  // The sprites' half size, and a pixel for rasterisation's rounding.
  const float radius = 0.5f * 1.5f * view.layers.marker_size + 1.0f;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (with.at<cv::Vec3b>(y, x) == without.at<cv::Vec3b>(y, x)) continue;
      bool near = false;
      for (int k = 0; k < kNumFPs && !near; ++k) {
        const Eigen::Vector2f p = to_framebuffer(view, t.detected_fps.col(k));
        near = std::abs(p.x() - x) <= radius && std::abs(p.y() - y) <= radius;
      }
      changed_far += !near;
    }
  }
  const int wrong_decisions = *e.visibility_errors;
  EXPECT_GE(right, kNumFPs - wrong_decisions - 2) << "a few may overlap";
  EXPECT_EQ(wrong, wrong_decisions);
  EXPECT_EQ(changed_far, 0);
  EXPECT_GT(cv::norm(with, without, cv::NORM_L1), 0.0);
}

// The moved SP is drawn in its own colour over the SPs' blue, with an arrow behind it
// pointing the way it moved.
TEST_F(MoveExplanation, TheMovedSpIsHighlightedWithAnArrowFromWhereItWas) {
  const Trace& t = scene_.registration->trace;
  const int move = 149;
  const Move& m = t.moves[move];
  ui::ViewState view = bare(move);
  const cv::Mat without = render(view);
  view.layers.sps = true;
  const cv::Mat with = render(view);
  for (int j = 0; j < m.sp_positions.cols(); ++j) {
    const cv::Vec3b c = at(with, to_framebuffer(view, m.sp_positions.col(j)));
    EXPECT_TRUE(is(c, j == m.sp ? ui::kMovingSpColor : ui::kSpColor)) << "SP " << j << ": " << c;
  }
  const Eigen::Vector2f to = to_framebuffer(view, m.sp_positions.col(m.sp));
  const Eigen::Vector2f from = to_framebuffer(view, ui::hypothesis_at(*scene_.registration, move).move->from);
  const Eigen::Vector2f d = (to - from).normalized();
  // Along the shaft, behind the SP's marker (0.9 marker sizes) and before the arrow's tail.
  const float size = view.layers.marker_size;
  int on_shaft = 0;
  for (const float back : {1.3f, 1.8f, 2.4f, 3.0f})
    on_shaft += is(at(with, to - back * size * d), ui::kMovingSpColor);
  EXPECT_GE(on_shaft, 3);
  EXPECT_TRUE(is(at(without, to - 1.8f * size * d), {0.09f, 0.09f, 0.11f}, 2)) << "background";
  // Sideways of the shaft, it is not drawn.
  const Eigen::Vector2f side(-d.y(), d.x());
  EXPECT_FALSE(is(at(with, to - 1.8f * size * d + 1.5f * size * side), ui::kMovingSpColor));
}

// The hypothesis's FPs are light discs with a dark rim, so that they read on any image.
TEST_F(MoveExplanation, HypothesisFpsHaveADarkOutline) {
  ui::ViewState view = bare(ui::kMoveInitial);
  view.layers.sps = true;
  view.layers.image = true;
  const cv::Mat frame = render(view);
  const ui::HypothesisOverlay h = ui::hypothesis_at(*scene_.registration, ui::kMoveInitial);
  const float radius = 0.5f * 0.9f * view.layers.marker_size;
  int outlined = 0;
  for (int k = 0; k < kNumFPs; ++k) {
    const Eigen::Vector2f p = to_framebuffer(view, h.projected.fps.col(k));
    bool dark_rim = false;  // somewhere within the rim's 1.2 pixels (rasterisation rounds)
    for (const float in : {0.3f, 0.7f, 1.1f}) {
      const cv::Vec3b c = at(frame, p + Eigen::Vector2f(radius - in, 0));
      dark_rim |= c[0] < 60 && c[1] < 60 && c[2] < 60;
    }
    outlined += is(at(frame, p), ui::kHypothesisFpColor, 8) && dark_rim;
  }
  EXPECT_GE(outlined, kNumFPs - 4) << "some lie under other markers";
}

}  // namespace
}  // namespace shr
