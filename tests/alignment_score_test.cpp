#include "shr/alignment_score.h"

#include <gtest/gtest.h>

#include "shr/state_descriptor.h"
#include "shr/synthetic_world.h"
#include "test_support.h"

namespace shr {
namespace {

TEST(ConfidenceMapSampling, BilinearAndPolylineKnownAnswers) {
  cv::Mat m = cv::Mat::zeros(4, 4, CV_32F);
  m.at<float>(1, 1) = 1.0f;
  m.at<float>(1, 2) = 3.0f;
  EXPECT_FLOAT_EQ(sample_bilinear(m, {1, 1}), 1.0f);
  EXPECT_FLOAT_EQ(sample_bilinear(m, {1.5f, 1}), 2.0f);
  EXPECT_FLOAT_EQ(sample_bilinear(m, {1.5f, 1.5f}), 1.0f);
  EXPECT_FLOAT_EQ(sample_bilinear(m, {-3, 1}), 0.0f);
  const cv::Mat c(10, 10, CV_32F, cv::Scalar(0.25f));
  Eigen::Matrix2Xf line(2, 3);
  line << 1, 5, 5, 1, 1, 8;
  const PolylineSamples s = sample_polyline(c, Eigen::Matrix<float, 2, 3>::Identity(), line);
  EXPECT_FLOAT_EQ(s.mean(), 0.25f);
  EXPECT_EQ(s.count, 1 + 4 + 7);  // the first vertex, then every map pixel along 4 + 7
}

class OnGeneratedMaps : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = test::default_model();
    if (!model_) GTEST_SKIP() << "the default model (npm package) is not available here";
    SynthConfig c;
    c.occlusion_levels = {0.09f};
    c.pose.fixed = Eigen::Vector3f(25, -5, 8);
    sample_ = synthesize(*model_, "default", c, 21, 0);
    reg_.emplace(*model_, model_->shape(sample_.truth->identity, sample_.truth->expression));
    maps_ = ScoreMaps::from(sample_);
    for (int k = 0; k < kNumFPs; ++k) visible_[k] = sample_.truth->fp_visibility->visible(k);
  }
  AlignmentScore score_at(const WeakPerspective& p) const {
    return alignment_score(maps_, project_hypothesis(*reg_, p), visible_);
  }
  std::optional<FaceModel> model_;
  Sample sample_;
  std::optional<RegistrationModel> reg_;
  ScoreMaps maps_;
  std::array<bool, kNumFPs> visible_{};
};

TEST_F(OnGeneratedMaps, ScoreIsHighestAtTheTruePose) {
  const WeakPerspective truth = sample_.truth->pose->camera;
  const AlignmentScore at_truth = score_at(truth);
  // A visible peak (amplitude 0.85, sigma 1.3) blurred by 1.5 map px peaks at
  // 0.85 * 1.3^2 / (1.3^2 + 1.5^2) = 0.36; localisation noise lowers it a little.
  EXPECT_GT(at_truth.s1, 0.25f);
  EXPECT_LT(at_truth.s1, 0.37f);
  for (const Eigen::Vector2f shift :
       {Eigen::Vector2f(4, 0), Eigen::Vector2f(0, -4), Eigen::Vector2f(10, 10)}) {
    WeakPerspective p = truth;
    p.translation += shift;
    EXPECT_LT(score_at(p).s, at_truth.s) << shift.transpose();
  }
  for (const Eigen::Vector3f d :
       {Eigen::Vector3f(8, 0, 0), Eigen::Vector3f(0, 8, 0), Eigen::Vector3f(0, 0, 6)}) {
    const Eigen::Vector3f a = truth.angles() + d;
    const WeakPerspective p =
        WeakPerspective::from_angles(truth.scale, a[0], a[1], a[2], truth.translation);
    EXPECT_LT(score_at(p).s, at_truth.s) << d.transpose();
  }
  WeakPerspective bigger = truth;
  bigger.scale *= 1.08f;
  EXPECT_LT(score_at(bigger).s, at_truth.s);
}

TEST_F(OnGeneratedMaps, ScoreRisesAsTheModelMovesOntoTheMaps) {
  const WeakPerspective truth = sample_.truth->pose->camera;
  float previous = -1;
  for (float off : {12.0f, 8.0f, 4.0f, 0.0f}) {
    WeakPerspective p = truth;
    p.translation.x() += off;
    const float s = score_at(p).s;
    EXPECT_GT(s, previous) << "offset " << off;
    previous = s;
  }
}

TEST_F(OnGeneratedMaps, StateHasThePapersSizeAndSensesMisalignment) {
  const WeakPerspective truth = sample_.truth->pose->camera;
  const Eigen::VectorXf aligned =
      state_descriptor(maps_, project_hypothesis(*reg_, truth), visible_);
  ASSERT_EQ(aligned.size(), 544);
  WeakPerspective shifted = truth;
  shifted.translation += Eigen::Vector2f(9, 0);
  const Eigen::VectorXf off = state_descriptor(maps_, project_hypothesis(*reg_, shifted), visible_);
  const float aligned_bits = aligned.head(kNumFPs * kFpDescriptorBits).sum();
  const float off_bits = off.head(kNumFPs * kFpDescriptorBits).sum();
  EXPECT_GT(off_bits, aligned_bits + 20) << "a 9 px shift sets many FP bits";
  // Occluded FPs contribute zeros, whatever the maps say.
  for (int k = 0; k < kNumFPs; ++k) {
    if (!visible_[k])
      EXPECT_EQ(off.segment(k * kFpDescriptorBits, kFpDescriptorBits).sum(), 0.0f) << k;
  }
  // The z-scores are centred and unit.
  const Eigen::VectorXf z = aligned.tail(2 * kNumFPs);
  float x_sum = 0, x_squares = 0;
  for (int k = 0; k < kNumFPs; ++k) x_sum += z[2 * k], x_squares += z[2 * k] * z[2 * k];
  EXPECT_NEAR(x_sum / kNumFPs, 0.0f, 1e-4f);
  EXPECT_NEAR(x_squares / kNumFPs, 1.0f, 1e-3f);
}

// Noise-free maps with a peak exactly under each projected landmark: every bit is 0.
TEST_F(OnGeneratedMaps, DescriptorIsAllZerosWhenAligned) {
  const Hypothesis h = project_hypothesis(*reg_, sample_.truth->pose->camera);
  DetectorModel clean;
  clean.weak_visible_probability = clean.see_through_probability = 0;
  clean.localisation_noise = clean.nfp_localisation_noise = 0;
  clean.clutter_blobs = 0;
  clean.pixel_noise = 0;
  clean.visible_amplitude_jitter = 0;
  std::mt19937_64 rng(1);
  const Eigen::Matrix<float, 2, 3> to_image = sample_.fp_maps->map_to_image;
  DetectorInput fp{h.fps, std::vector<bool>(kNumFPs, false), {}};
  Sample s = sample_;
  s.fp_maps = simulate_fp_maps(clean, fp, sample_.fp_maps->size(), to_image, rng);
  const ScoreMaps maps = ScoreMaps::from(s);
  std::array<bool, kNumFPs> all;
  all.fill(true);
  const Eigen::VectorXf tau = state_descriptor(maps, h, all);
  EXPECT_EQ(tau.head(kNumFPs * kFpDescriptorBits).sum(), 0.0f);
}

TEST(ScoreMaps, NeedBothMaps) {
  Sample s;
  s.id = "x";
  EXPECT_THROW(ScoreMaps::from(s), std::invalid_argument);
}

}  // namespace
}  // namespace shr
