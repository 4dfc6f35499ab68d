#include "shr/data/face_view.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "test_support.h"

namespace shr {
namespace {

// A 200x200 noise photo with landmarks filling the box [50, 150] x [60, 140].
Sample noise_face() {
  Sample s;
  s.id = "face_1";
  s.image = cv::Mat(200, 200, CV_8UC3);
  cv::randu(s.image, cv::Scalar::all(0), cv::Scalar::all(255));
  GroundTruth t;
  t.fps.resize(2, kNumFPs);
  t.nfps.resize(2, kNumNFPs);
  for (int k = 0; k < kNumFPs; ++k) t.fps.col(k) << 60.0f + 4.0f * k, 70.0f + 3.0f * (k % 5);
  for (int k = 0; k < kNumNFPs; ++k) t.nfps.col(k) << 50.0f + 5.0f * k, 100.0f + 2.0f * (k % 3);
  t.fps.col(0) << 150, 60;   // the box's top right
  t.nfps.col(20) << 100, 140;  // and its bottom
  s.truth = t;
  s.roi = landmark_roi(t.fps, t.nfps);
  return s;
}

TEST(FaceView, PlainViewIsTheLandmarkCropAtTheViewsSize) {
  const Sample s = noise_face();
  EXPECT_EQ(landmark_crop(s), cv::Rect2f(20, 20, 160, 160)) << "1.6 x 100, centred on (100, 100)";
  const FaceView v = face_view(s, 80);
  ASSERT_EQ(v.image.size(), cv::Size(80, 80));
  // Scale 0.5 about the crop's centre: image (150, 60) -> view (64.75, 19.75).
  EXPECT_NEAR(v.fps(0, 0), 64.75f, 1e-4f);
  EXPECT_NEAR(v.fps(1, 0), 19.75f, 1e-4f);
  const Eigen::Matrix2Xf back = (v.view_to_image.leftCols<2>() * v.fps).colwise() + v.view_to_image.col(2);
  EXPECT_LT((back - s.truth->fps).cwiseAbs().maxCoeff(), 1e-3f);
  for (bool o : v.fp_occluded) EXPECT_FALSE(o);
}

TEST(FaceView, MirroringSwapsLeftAndRight) {
  EXPECT_EQ(fp_mirror()[0], 5) << "r_brow_outer <-> l_brow_outer";
  EXPECT_EQ(fp_mirror()[6], 11) << "r_eye_outer <-> l_eye_outer";
  EXPECT_EQ(fp_mirror()[13], 13) << "the nose tip stays";
  EXPECT_EQ(fp_mirror()[15], 17) << "mouth corners";
  EXPECT_EQ(fp_mirror()[18], 18) << "the chin stays";
  EXPECT_EQ(nfp_mirror()[0], 16);
  EXPECT_EQ(nfp_mirror()[8], 8);
  EXPECT_EQ(nfp_mirror()[19], 19) << "the nose ridge stays";
  for (int k = 0; k < kNumFPs; ++k) EXPECT_EQ(fp_mirror()[fp_mirror()[k]], k);
  for (int k = 0; k < kNumNFPs; ++k) EXPECT_EQ(nfp_mirror()[nfp_mirror()[k]], k);

  // Only mirroring: a mirrored view's r_brow_outer is where the plain view's l_brow_outer is,
  // reflected about the view's centre line.
  AugmentationSettings only_mirror;
  only_mirror.rotation = only_mirror.scale = only_mirror.translation = only_mirror.colour = 0;
  only_mirror.occlusion_probability = 0;
  const Sample s = noise_face();
  const FaceView plain = face_view(s, 100);
  int mirrored = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    const FaceView v = augmented_face_view(s, 100, kViewContext, only_mirror, seed);
    const bool m = std::abs(v.fps(0, 0) - plain.fps(0, 0)) > 1e-3f;
    mirrored += m;
    const FaceView& expect = plain;
    for (int k = 0; k < kNumFPs; ++k) {
      const int from = m ? fp_mirror()[k] : k;
      EXPECT_NEAR(v.fps(0, k), m ? 99.0f - expect.fps(0, from) : expect.fps(0, from), 1e-3f);
      EXPECT_NEAR(v.fps(1, k), expect.fps(1, from), 1e-3f);
    }
    if (m) EXPECT_EQ(v.image.at<cv::Vec3b>(30, 10), plain.image.at<cv::Vec3b>(30, 89));
  }
  EXPECT_GT(mirrored, 0);
  EXPECT_LT(mirrored, 8);
}

TEST(FaceView, SameSeedSameViewAndOccludersLabelTheLandmarksUnderThem) {
  const Sample s = noise_face();
  AugmentationSettings clean, occluded;
  clean.occlusion_probability = 0;
  occluded.occlusion_probability = 1;
  occluded.occlusion_level_min = occluded.occlusion_level_max = 0.3f;
  const FaceView a = augmented_face_view(s, 96, kViewContext, occluded, 7);
  const FaceView b = augmented_face_view(s, 96, kViewContext, occluded, 7);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.image, augmented_face_view(s, 96, kViewContext, occluded, 8).image, cv::NORM_INF), 0.0);
  int flagged = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const FaceView with = augmented_face_view(s, 96, kViewContext, occluded, seed);
    const FaceView without = augmented_face_view(s, 96, kViewContext, clean, seed);
    EXPECT_LT((with.fps - without.fps).cwiseAbs().maxCoeff(), 1e-4f) << "same geometry";
    // The patch is where the two views differ (one patch: the bounding box of the changes).
    cv::Mat diff;
    cv::absdiff(with.image, without.image, diff);
    cv::cvtColor(diff, diff, cv::COLOR_RGB2GRAY);
    const cv::Rect2f patch = cv::boundingRect(diff > 0);
    ASSERT_GT(patch.area(), 0.0f);
    for (int k = 0; k < kNumFPs; ++k) {
      const cv::Point2f p(with.fps(0, k), with.fps(1, k));
      const cv::Rect2f inner(patch.x + 1.5f, patch.y + 1.5f, patch.width - 4, patch.height - 4);
      const cv::Rect2f outer(patch.x - 1.5f, patch.y - 1.5f, patch.width + 2, patch.height + 2);
      flagged += with.fp_occluded[k];
      if (inner.contains(p)) EXPECT_TRUE(with.fp_occluded[k]) << "FP " << k << ", seed " << seed;
      if (!outer.contains(p)) EXPECT_FALSE(with.fp_occluded[k]) << "FP " << k << ", seed " << seed;
    }
  }
  EXPECT_GT(flagged, 5) << "30 % of the ROI covers some FPs";
}

TEST(FaceView, RefusesWhatItCannotView) {
  Sample s = noise_face();
  s.truth.reset();
  EXPECT_EQ(test::error_message([&] { face_view(s, 64); }),
            "sample face_1: a face view needs its ground-truth landmarks");
  s = noise_face();
  s.image = cv::Mat();
  EXPECT_EQ(test::error_message([&] { face_view(s, 64); }), "sample face_1: a face view needs its RGB image");
}

}  // namespace
}  // namespace shr
