#include "shr/synthetic/synthetic_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "shr/model/face_model_io.h"
#include "shr/model/yaw_limit.h"
#include "shr/registration/visibility_features.h"
#include "test_support.h"

namespace shr {
namespace {

class SyntheticWorld : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = test::default_model();
    if (!model_) GTEST_SKIP() << "the default model (npm package) is not available here";
  }
  Sample make(const SynthConfig& c, uint64_t seed, int index) const {
    return synthesize(*model_, "default", c, seed, index);
  }
  std::optional<FaceModel> model_;
};

bool inside(const cv::Rect2f& r, const Eigen::Vector2f& p) {
  return p.x() >= r.x && p.x() <= r.x + r.width && p.y() >= r.y && p.y() <= r.y + r.height;
}

TEST_F(SyntheticWorld, SameSeedAndIndexSameSample) {
  const SynthConfig c;
  const Sample a = make(c, 7, 12), b = make(c, 7, 12), other = make(c, 7, 13);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.fp_maps->maps[4], b.fp_maps->maps[4], cv::NORM_INF), 0.0);
  EXPECT_EQ(a.truth->fps, b.truth->fps);
  EXPECT_EQ(a.provenance, b.provenance);
  EXPECT_NE(a.truth->pose->yaw, other.truth->pose->yaw);
  EXPECT_GT(cv::norm(a.image, other.image, cv::NORM_L1), 0.0);
}

TEST_F(SyntheticWorld, VisibleFpsLandOnTheirPeaks) {
  SynthConfig c;
  c.detector.weak_visible_probability = 0;
  int visible = 0, on_peak = 0;
  for (int i = 0; i < 20; ++i) {
    const Sample s = make(c, 1, i);
    for (int k = 0; k < kNumFPs; ++k) {
      if (!s.truth->fp_visibility->visible(k)) continue;
      cv::Point p;
      cv::minMaxLoc(s.fp_maps->maps[k], nullptr, nullptr, nullptr, &p);
      const Eigen::Vector2f peak = s.fp_maps->to_image(Eigen::Vector2f(p.x, p.y));
      ++visible;
      on_peak += (peak - s.truth->fps.col(k)).norm() <= 1.5f * 3.2f;  // 1.5 map px
    }
  }
  ASSERT_GT(visible, 100);
  EXPECT_GE(on_peak, 0.95 * visible) << on_peak << " of " << visible;
}

TEST_F(SyntheticWorld, OccludedFpsAreUnderAPatchOrBehindTheFace) {
  SynthConfig occluded;
  occluded.occlusion_levels = {0.25f};
  SynthConfig clean = occluded;
  clean.occlusion_levels = {0.0f};
  for (int i = 0; i < 10; ++i) {
    const Sample s = make(occluded, 2, i), c = make(clean, 2, i);
    // The same face: pose and shape are drawn before the occluders.
    ASSERT_EQ(s.truth->fps, c.truth->fps);
    ASSERT_EQ(s.truth->occluders.size(), 1u);
    const cv::Rect2f& r = s.truth->occluders[0].rect;
    // The images differ only under the patch.
    cv::Mat diff;
    cv::absdiff(s.image, c.image, diff);
    cv::Mat outside = diff.clone();
    cv::rectangle(
        outside, cv::Point(static_cast<int>(std::floor(r.x)), static_cast<int>(std::floor(r.y))),
        cv::Point(static_cast<int>(std::ceil(r.br().x)), static_cast<int>(std::ceil(r.br().y))),
        cv::Scalar::all(0), cv::FILLED);
    EXPECT_EQ(cv::norm(outside, cv::NORM_INF), 0.0) << "sample " << i;
    for (int k = 0; k < kNumFPs; ++k) {
      EXPECT_EQ(s.truth->fp_visibility->externally_occluded[k], inside(r, s.truth->fps.col(k)));
      EXPECT_EQ(s.truth->fp_visibility->self_occluded[k], c.truth->fp_visibility->self_occluded[k]);
      EXPECT_FALSE(c.truth->fp_visibility->externally_occluded[k]);
    }
  }
}

TEST_F(SyntheticWorld, SelfOcclusionFollowsThePose) {
  SynthConfig c;
  c.occlusion_levels = {0.0f};
  c.pose.fixed = Eigen::Vector3f(0, 0, 0);
  const Sample frontal = make(c, 3, 0);
  for (int k = 0; k < kNumFPs; ++k)
    EXPECT_FALSE(frontal.truth->fp_visibility->self_occluded[k]) << k;
  c.pose.fixed = Eigen::Vector3f(70, 0, 0);
  const Sample turned = make(c, 3, 0);
  EXPECT_TRUE(turned.truth->fp_visibility->self_occluded[11]) << "l_eye_outer, turned away";
  EXPECT_FALSE(turned.truth->fp_visibility->self_occluded[6]) << "r_eye_outer, turned towards";
  EXPECT_FLOAT_EQ(turned.truth->pose->yaw, 70.0f);
}

TEST_F(SyntheticWorld, OccludersCoverTheRequestedFractionInsideTheRoi) {
  for (float level : {0.01f, 0.04f, 0.09f, 0.16f, 0.25f}) {
    SynthConfig c;
    c.occlusion_levels = {level};
    c.occluder_aspect_max = 2.0f;
    for (int i = 0; i < 8; ++i) {
      const Sample s = make(c, 4, i);
      ASSERT_EQ(s.truth->occluders.size(), 1u);
      const cv::Rect2f& r = s.truth->occluders[0].rect;
      EXPECT_NEAR(r.area() / s.roi.area(), level, 0.01f * level) << "level " << level;
      EXPECT_GE(r.x, s.roi.x - 1e-3f);
      EXPECT_GE(r.y, s.roi.y - 1e-3f);
      EXPECT_LE(r.br().x, s.roi.br().x + 1e-3f);
      EXPECT_LE(r.br().y, s.roi.br().y + 1e-3f);
    }
  }
}

TEST_F(SyntheticWorld, PosesStayInTheRangeAndFrameTheFace) {
  SynthConfig c;
  c.pose.kind = PoseDistribution::Kind::Normal;
  float largest_yaw = 0;
  for (int i = 0; i < 40; ++i) {
    const Sample s = make(c, 5, i);
    const PoseTruth& p = *s.truth->pose;
    EXPECT_LE(std::abs(p.yaw), 90.0f);
    EXPECT_LE(std::abs(p.pitch), 30.0f);
    EXPECT_LE(std::abs(p.roll), 30.0f);
    largest_yaw = std::max(largest_yaw, std::abs(p.yaw));
    // The landmarks' box is 1/1.6 of the image side, within the scale jitter.
    const float side = std::max(s.roi.width, s.roi.height);
    EXPECT_GE(side, 256.0f / 1.6f * 0.9f - 0.5f);
    EXPECT_LE(side, 256.0f / 1.6f * 1.1f + 0.5f);
  }
  EXPECT_GT(largest_yaw, 30.0f);
}

// By default the yaw is drawn within the model's limit, where it shows none of its inside
// (the default face is a back-less mask: turned further it is a hollow mask); the paper's
// +-90 is there when asked for.
TEST_F(SyntheticWorld, TheDefaultYawRangeIsTheModelsLimit) {
  const float limit = yaw_limit(*model_, PoseDistribution{}.pitch_max);
  ASSERT_LT(limit, 90.0f);
  const auto largest_yaw = [&](const SynthConfig& c) {
    float largest = 0;
    for (int i = 0; i < 40; ++i) largest = std::max(largest, std::abs(make(c, 3, i).truth->pose->yaw));
    return largest;
  };
  const float by_default = largest_yaw(SynthConfig{});
  EXPECT_LE(by_default, limit);
  EXPECT_GT(by_default, limit - 15);  // the range is used, not just its middle
  SynthConfig paper;
  paper.pose.yaw_max = 90;
  EXPECT_GT(largest_yaw(paper), limit);
  // Resolving the range once for many samples makes the same samples.
  const SynthConfig resolved = for_model(SynthConfig{}, *model_);
  ASSERT_TRUE(resolved.pose.yaw_max);
  EXPECT_EQ(*resolved.pose.yaw_max, limit);
  EXPECT_EQ(cv::norm(make(resolved, 3, 1).image, make(SynthConfig{}, 3, 1).image, cv::NORM_INF), 0.0);
}

TEST_F(SyntheticWorld, GenericModelWhenThereIsNoBasis) {
  const Sample s = make(SynthConfig{}, 6, 0);
  EXPECT_EQ(s.truth->identity.size(), 0);  // the canonical mesh has no identity basis
  const auto path = test::ict_model_path();
  if (!path) return;
  const FaceModel ict = load_face_model(path->string());
  const Sample p = synthesize(ict, path->string(), SynthConfig{}, 6, 0);
  ASSERT_EQ(p.truth->identity.size(), 60);
  EXPECT_LE(p.truth->identity.cwiseAbs().maxCoeff(), 3.0f);
  EXPECT_EQ(p.truth->expression.size(), 15);
}

// Area under the ROC curve of a score that should be higher for occluded landmarks.
double auc(std::vector<std::pair<float, bool>> scored) {
  std::sort(scored.begin(), scored.end());
  double positives = 0, negatives = 0, rank_sum = 0;
  for (size_t i = 0; i < scored.size(); ++i) {
    if (scored[i].second) {
      positives += 1;
      rank_sum += static_cast<double>(i + 1);
    } else {
      negatives += 1;
    }
  }
  return (rank_sum - positives * (positives + 1) / 2) / (positives * negatives);
}

// The maps must let the paper's features tell occluded from visible FPs often, but not
// always: a classifier on them has something to learn and something to get wrong.
TEST_F(SyntheticWorld, VisibilityIsInferableButNotTrivially) {
  SynthConfig c;
  c.occlusion_levels = {0.09f, 0.16f, 0.25f};
  std::vector<std::pair<float, bool>> f1, f2;
  for (int i = 0; i < 60; ++i) {
    const Sample s = make(c, 8, i);
    for (int k = 0; k < kNumFPs; ++k) {
      const VisibilityFeatures f = visibility_features(s.fp_maps->maps[k], 0.3f);
      const bool occluded = !s.truth->fp_visibility->visible(k);
      f1.emplace_back(f.f1, occluded);
      f2.emplace_back(-f.f2, occluded);  // less mass in high-confidence pixels when occluded
    }
  }
  const double auc1 = auc(f1), auc2 = auc(f2);
  ::testing::Test::RecordProperty("auc_f1", std::to_string(auc1));
  ::testing::Test::RecordProperty("auc_f2", std::to_string(auc2));
  std::printf("visibility separability: AUC(f1) = %.3f, AUC(f2, t2 = 0.3) = %.3f\n", auc1, auc2);
  for (double a : {auc1, auc2}) {
    EXPECT_GT(a, 0.8);
    EXPECT_LT(a, 0.99);
  }
}

TEST_F(SyntheticWorld, RejectsSettingsOutOfRange) {
  SynthConfig c;
  c.occlusion_levels = {1.5f};
  EXPECT_THROW(make(c, 1, 0), std::invalid_argument);
  c = SynthConfig{};
  c.pose.yaw_max = 120;
  EXPECT_THROW(make(c, 1, 0), std::invalid_argument);
  c = SynthConfig{};
  c.image = {8, 8};
  EXPECT_THROW(make(c, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace shr
