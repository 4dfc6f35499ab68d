// The Fig. 4 occluders on a sample with ground truth (as real photos get them).
#include "shr/data/occluders.h"

#include <gtest/gtest.h>

#include "shr/synthetic/synthetic_world.h"
#include "test_support.h"

namespace shr {
namespace {

TEST(Occluders, OccludeASampleWithGroundTruth) {
  const auto model = test::default_model();
  if (!model) GTEST_SKIP() << "the default model (npm package) is not available here";
  SynthConfig c;
  c.occlusion_levels = {0.0f};
  const Sample clean = synthesize(*model, "default", c, 5, 0);
  ASSERT_TRUE(clean.truth && clean.truth->occluders.empty());
  Sample s = clean;
  occlude_sample(s, 0.25f, {}, 3);
  ASSERT_EQ(s.truth->occluders.size(), 1u);
  const cv::Rect2f r = s.truth->occluders[0].rect;
  EXPECT_NEAR(r.area(), 0.25f * s.roi.area(), 1e-2f * s.roi.area());
  EXPECT_EQ((r & s.roi).area(), r.area()) << "inside the ROI";
  // Only the patch's pixels changed.
  cv::Mat changed;
  cv::compare(s.image, clean.image, changed, cv::CMP_NE);
  cv::Mat outside = changed.clone();
  const cv::Rect inner(cv::Point(static_cast<int>(std::floor(r.x)), static_cast<int>(std::floor(r.y))),
                       cv::Point(static_cast<int>(std::ceil(r.br().x)) + 1, static_cast<int>(std::ceil(r.br().y)) + 1));
  outside(inner & cv::Rect(0, 0, outside.cols, outside.rows)).setTo(0);
  EXPECT_EQ(cv::countNonZero(outside.reshape(1)), 0);
  // The FPs under the patch are marked occluded, the others not.
  for (int k = 0; k < kNumFPs; ++k) {
    const bool under = r.contains({s.truth->fps(0, k), s.truth->fps(1, k)});
    EXPECT_EQ(s.truth->fp_visibility->externally_occluded[k], under) << k;
  }
  EXPECT_FALSE(s.fp_maps || s.nfp_maps) << "the maps no longer describe the image";
  // The same seed, the same patch; a sample without truth or a bad level is refused.
  Sample again = clean;
  occlude_sample(again, 0.25f, {}, 3);
  EXPECT_EQ(again.truth->occluders[0].rect, r);
  Sample bare;
  EXPECT_THROW(occlude_sample(bare, 0.1f, {}, 1), std::invalid_argument);
  EXPECT_THROW(occlude_sample(again, 1.5f, {}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace shr
