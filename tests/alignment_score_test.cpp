#include "shr/registration/alignment_score.h"

#include <gtest/gtest.h>

#include <cmath>

#include "shr/registration/state_descriptor.h"
#include "shr/synthetic/synthetic_world.h"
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
  const Eigen::Matrix2Xf at = polyline_points(Eigen::Matrix<float, 2, 3>::Identity(), line);
  ASSERT_EQ(at.cols(), 1 + 4 + 7);  // the first vertex, then every map pixel along 4 + 7
  EXPECT_TRUE(at.col(0).isApprox(Eigen::Vector2f(1, 1)));
  EXPECT_TRUE(at.col(2).isApprox(Eigen::Vector2f(3, 1)));
  EXPECT_TRUE(at.col(4).isApprox(Eigen::Vector2f(5, 1)));  // a vertex
  EXPECT_TRUE(at.col(11).isApprox(Eigen::Vector2f(5, 8)));
  // In image pixels of a map at half resolution, the same line is sampled half as often.
  Eigen::Matrix<float, 2, 3> half;
  half << 2, 0, 0, 0, 2, 0;
  EXPECT_EQ(polyline_points(half, 2 * line).cols(), 1 + 4 + 7);
}

// The fast path (all four taps inside) and the edge path (taps past the edge read 0) on a
// ramp, where bilinear interpolation is exact: v(x, y) = x + 10 y.
TEST(ConfidenceMapSampling, InteriorAndEdgeTapsOnARamp) {
  cv::Mat ramp(4, 5, CV_32F);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) ramp.at<float>(y, x) = static_cast<float>(x + 10 * y);
  EXPECT_FLOAT_EQ(sample_bilinear(ramp, {1.25f, 2.5f}), 26.25f);
  EXPECT_FLOAT_EQ(sample_bilinear(ramp, {0, 0}), 0.0f);
  EXPECT_FLOAT_EQ(sample_bilinear(ramp, {3, 2}), 23.0f);
  EXPECT_FLOAT_EQ(sample_bilinear(ramp, {4, 3}), 34.0f);  // the last pixel: its taps beyond are 0
  EXPECT_FLOAT_EQ(sample_bilinear(ramp, {4.5f, 1}), 0.5f * 14.0f);   // half on the last column
  EXPECT_FLOAT_EQ(sample_bilinear(ramp, {2, -0.5f}), 0.5f * 2.0f);   // half above the first row
  EXPECT_FLOAT_EQ(sample_bilinear(ramp, {-0.25f, 1}), 0.75f * 10.0f);
  EXPECT_FLOAT_EQ(sample_bilinear(ramp, {-1, 1}), 0.0f);
  EXPECT_FLOAT_EQ(sample_bilinear(ramp, {5, 1}), 0.0f);
  EXPECT_FLOAT_EQ(sample_bilinear(ramp, {std::nanf(""), 1}), 0.0f);
  EXPECT_FLOAT_EQ(sample_bilinear(ramp, {1e30f, 1}), 0.0f);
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

// Maps with one peak: FP 0's map peaks at map pixel (20, 30); H_b^Σ is a horizontal ridge
// along map row 40. Maps are at half the image's resolution.
ScoreMaps peak_and_ridge_maps() {
  ScoreMaps m;
  m.fp.map_to_image << 2, 0, 0, 0, 2, 0;
  m.nfp_to_image = m.fp.map_to_image;
  for (int k = 0; k < kNumFPs; ++k) m.fp.maps.push_back(cv::Mat::zeros(80, 80, CV_32F));
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 80; ++x)
      m.fp.maps[0].at<float>(y, x) = std::exp(-0.02f * ((x - 20) * (x - 20) + (y - 30) * (y - 30)));
  m.nfp_sum = cv::Mat::zeros(80, 80, CV_32F);
  for (int y = 0; y < 80; ++y) m.nfp_sum.row(y).setTo(std::exp(-0.05f * (y - 40) * (y - 40)));
  return m;
}

// A hypothesis with FP 0 at image (2*cx, 2*cy) and all NFPs along image row 2*ny.
Hypothesis hypothesis_at(float cx, float cy, float ny) {
  Hypothesis h;
  h.fps = Eigen::Matrix2Xf::Constant(2, kNumFPs, 100.0f);
  h.fps.col(0) = Eigen::Vector2f(2 * cx, 2 * cy);
  h.nfps.resize(2, kNumNFPs);
  for (int k = 0; k < kNumNFPs; ++k) h.nfps.col(k) = Eigen::Vector2f(10.0f + 6.0f * k, 2 * ny);
  return h;
}

TEST(StateSamples, PatternAndNormalSamplesWithTheirBits) {
  const ScoreMaps maps = peak_and_ridge_maps();
  std::array<bool, kNumFPs> visible;
  visible.fill(true);
  const StateSamples on = state_samples(maps, hypothesis_at(20, 30, 40), visible);
  const DescriptorSamples& fp = on.fps[0];
  EXPECT_TRUE(fp.centre.isApprox(Eigen::Vector2f(40, 60)));
  EXPECT_NEAR(fp.centre_value, 1.0f, 1e-6f);
  ASSERT_EQ(fp.points.cols(), kFpDescriptorBits);
  // The pattern's offsets are in map pixels: twice as far in image pixels.
  for (int i = 0; i < kFpDescriptorBits; ++i) {
    EXPECT_TRUE(fp.points.col(i).isApprox(fp.centre + 2 * fp_pattern()[i])) << i;
    EXPECT_LT(fp.values[i], fp.centre_value) << i;
  }
  EXPECT_EQ(fp.bits.sum(), 0.0f) << "on the peak, every sample is lower: all zeros";
  for (const Eigen::Vector2f& o : fp_pattern())
    EXPECT_LE(o.cwiseAbs().maxCoeff(), 0.5f * kFpPatternSide) << "inside the 14x14 neighbourhood";
  // An NFP on the ridge: samples 2, 4, 6 map pixels above and below, all lower.
  const DescriptorSamples& nfp = on.nfps[5];
  for (int i = 0; i < kNfpDescriptorBits; ++i) {
    const float d = 2.0f * 2.0f * static_cast<float>(i % 3 + 1);
    EXPECT_NEAR(std::abs(nfp.points(1, i) - nfp.centre.y()), d, 1e-4f) << i;
    EXPECT_NEAR(nfp.points(0, i), nfp.centre.x(), 1e-4f) << i;
  }
  EXPECT_GT(nfp.points(1, 0) - nfp.centre.y(), 0.0f) << "the two sides are opposite";
  EXPECT_LT(nfp.points(1, 3) - nfp.centre.y(), 0.0f);
  EXPECT_EQ(nfp.bits.sum(), 0.0f);

  // Off the peak and the ridge (4 map pixels): the samples towards them are higher.
  const StateSamples off = state_samples(maps, hypothesis_at(16, 30, 36), visible);
  EXPECT_EQ(off.fps[0].bits[0], 1.0f) << "the sample at 0 degrees points at the peak";
  EXPECT_EQ(off.fps[0].bits[4], 0.0f) << "the one at 180 degrees away from it";
  const DescriptorSamples& above = off.nfps[5];  // image y grows downwards
  EXPECT_EQ(above.bits[0], 1.0f) << "2 map px towards the ridge is higher";
  EXPECT_EQ(above.bits[3], 0.0f);
  // τ is these bits in order.
  const Eigen::VectorXf tau = state_descriptor(maps, hypothesis_at(16, 30, 36), visible);
  EXPECT_EQ(tau.head(kFpDescriptorBits), off.fps[0].bits);
  EXPECT_EQ(tau.segment(kNumFPs * kFpDescriptorBits + 5 * kNfpDescriptorBits, kNfpDescriptorBits),
            above.bits);

  // An occluded FP keeps its samples for inspection, but its bits are zeros.
  visible[0] = false;
  const StateSamples hidden = state_samples(maps, hypothesis_at(16, 30, 36), visible);
  EXPECT_FALSE(hidden.fps[0].used);
  EXPECT_EQ(hidden.fps[0].bits.sum(), 0.0f);
  EXPECT_EQ(hidden.fps[0].values, off.fps[0].values);
}

TEST(SampleLine, SamplesTheRidgeAlongTheLineInImagePixels) {
  const ScoreMaps maps = peak_and_ridge_maps();
  Eigen::Matrix2Xf line(2, 2);
  line << 20, 60, 80, 80;  // image row 80 = map row 40, 20 map pixels long
  const LineSamples on = sample_line(maps, line);
  ASSERT_EQ(on.points.cols(), 21);
  EXPECT_TRUE(on.points.col(0).isApprox(Eigen::Vector2f(20, 80)));
  EXPECT_TRUE(on.points.col(20).isApprox(Eigen::Vector2f(60, 80)));
  EXPECT_NEAR(on.values.minCoeff(), 1.0f, 1e-6f);
  line.row(1).setConstant(88);  // 4 map pixels off the ridge
  EXPECT_NEAR(sample_line(maps, line).values.maxCoeff(), std::exp(-0.05f * 16), 1e-5f);
}

TEST(ScoreMaps, NeedBothMaps) {
  Sample s;
  s.id = "x";
  EXPECT_THROW(ScoreMaps::from(s), std::invalid_argument);
}

// Every map is checked before it is scored: a single NaN or infinity anywhere in any map is
// refused, naming the map.
TEST(ConfidenceMaps, ValidationFindsANonFiniteValueAnywhere) {
  ConfidenceMaps maps;
  maps.map_to_image << 2, 0, 0, 0, 2, 0;
  for (int k = 0; k < kNumFPs; ++k) maps.maps.push_back(cv::Mat(13, 17, CV_32F, cv::Scalar(0.25f)));
  EXPECT_NO_THROW(maps.validate("H_a", kNumFPs));
  for (const float bad : {std::nanf(""), INFINITY, -INFINITY}) {
    for (const cv::Point at : {cv::Point(0, 0), cv::Point(16, 12), cv::Point(9, 5)}) {
      ConfidenceMaps broken = maps;
      broken.maps[7] = maps.maps[7].clone();
      broken.maps[7].at<float>(at) = bad;
      try {
        broken.validate("H_a", kNumFPs);
        ADD_FAILURE() << bad << " at " << at << " not refused";
      } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "H_a: map 7 holds NaN or Inf");
      }
    }
  }
}

}  // namespace
}  // namespace shr
