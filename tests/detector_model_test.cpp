#include "shr/synthetic/detector_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "shr/registration/visibility_features.h"

namespace shr {
namespace {

// One landmark at image (100, 60) seen through 80x80 maps of a 256x256 image.
struct OneLandmark {
  Eigen::Matrix<float, 2, 3> to_image = covering_transform({80, 80}, {256, 256});
  DetectorInput input(bool hidden) const {
    DetectorInput in;
    in.points = Eigen::Vector2f(100, 60);
    in.hidden = {hidden};
    in.tangents = Eigen::Vector2f(0, 1);  // a vertical contour
    return in;
  }
};

cv::Point argmax(const cv::Mat& m) {
  cv::Point p;
  cv::minMaxLoc(m, nullptr, nullptr, nullptr, &p);
  return p;
}

TEST(DetectorModel, VisiblePeakIsSharpAndOnTheTruth) {
  DetectorModel m;
  m.weak_visible_probability = 0;
  const OneLandmark l;
  int near = 0;
  for (uint64_t seed = 0; seed < 50; ++seed) {
    std::mt19937_64 rng(seed);
    const ConfidenceMaps maps = simulate_fp_maps(m, l.input(false), {80, 80}, l.to_image, rng);
    const Eigen::Vector2f truth = maps.to_map({100, 60});
    const cv::Point p = argmax(maps.maps[0]);
    near += (Eigen::Vector2f(p.x, p.y) - truth).norm() <= 1.5f;
    double hi = 0;
    cv::minMaxLoc(maps.maps[0], nullptr, &hi);
    EXPECT_GE(hi, m.visible_amplitude - m.visible_amplitude_jitter - 0.15);  // sampled off-peak
  }
  EXPECT_GE(near, 45);  // localisation noise 0.5 map px: almost always within 1.5 px
}

TEST(DetectorModel, OccludedResponseIsWeakBroadAndLongTailed) {
  DetectorModel m;
  m.see_through_probability = 0;
  const OneLandmark l;
  float visible_f1 = 0, occluded_f1 = 0, visible_max = 0, occluded_max = 0;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    std::mt19937_64 a(seed), b(seed);
    const cv::Mat v = simulate_fp_maps(m, l.input(false), {80, 80}, l.to_image, a).maps[0];
    const cv::Mat o = simulate_fp_maps(m, l.input(true), {80, 80}, l.to_image, b).maps[0];
    visible_f1 += visibility_features(v, 0.3f).f1;
    occluded_f1 += visibility_features(o, 0.3f).f1;
    double hv = 0, ho = 0;
    cv::minMaxLoc(v, nullptr, &hv);
    cv::minMaxLoc(o, nullptr, &ho);
    visible_max += static_cast<float>(hv), occluded_max += static_cast<float>(ho);
  }
  EXPECT_GT(occluded_f1, 5 * visible_f1);       // a much larger response region
  EXPECT_LT(occluded_max, 0.6f * visible_max);  // lower contrast
}

TEST(DetectorModel, NfpPeakRunsAlongTheContour) {
  DetectorModel m;
  m.clutter_blobs = 0;
  m.pixel_noise = 0;
  const OneLandmark l;
  std::mt19937_64 rng(3);
  const cv::Mat map = simulate_nfp_maps(m, l.input(false), {80, 80}, l.to_image, rng).maps[0];
  // Second moments about the peak: the spread along the (vertical) tangent exceeds the
  // spread across it by the ratio of the sigmas.
  const cv::Moments mo = cv::moments(map);
  const double var_x = mo.mu20 / mo.m00, var_y = mo.mu02 / mo.m00;
  EXPECT_NEAR(std::sqrt(var_y / var_x), m.nfp_sigma_along / m.nfp_sigma_across, 0.3);
}

TEST(DetectorModel, SameGeneratorSameMapsAndValuesInUnitRange) {
  const DetectorModel m;
  const OneLandmark l;
  std::mt19937_64 a(11), b(11);
  const cv::Mat x = simulate_fp_maps(m, l.input(true), {80, 80}, l.to_image, a).maps[0];
  const cv::Mat y = simulate_fp_maps(m, l.input(true), {80, 80}, l.to_image, b).maps[0];
  EXPECT_EQ(cv::norm(x, y, cv::NORM_INF), 0.0);
  double lo = 0, hi = 0;
  cv::minMaxLoc(x, &lo, &hi);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
}

TEST(DetectorModel, ParametersReadAndWriteByName) {
  DetectorModel m;
  apply_detector_json(m, R"({"visible_sigma": 2.5, "clutter_blobs": 0})", "test");
  EXPECT_FLOAT_EQ(m.visible_sigma, 2.5f);
  EXPECT_EQ(m.clutter_blobs, 0);
  DetectorModel back;
  apply_detector_json(back, detector_json(m), "round trip");
  EXPECT_FLOAT_EQ(back.visible_sigma, 2.5f);
  EXPECT_FLOAT_EQ(back.occluded_tail, m.occluded_tail);
  try {
    apply_detector_json(m, R"({"visible_sigmaa": 1})", "d.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "d.json: field 'visible_sigmaa' is not a detector parameter");
  }
  EXPECT_THROW(apply_detector_json(m, R"({"pixel_noise": -1})", "d.json"), std::runtime_error);
}

TEST(VisibilityFeatures, MatchThePapersDefinitions) {
  cv::Mat m = cv::Mat::zeros(10, 10, CV_32F);
  m.at<float>(2, 2) = 1.0f;  // theta_a = 1: t1 = 0.1
  m.at<float>(5, 5) = 0.5f;
  m.at<float>(7, 1) = 0.05f;  // below t1
  const VisibilityFeatures f = visibility_features(m, 0.4f);
  EXPECT_FLOAT_EQ(f.f1, 2.0f / 100.0f);
  EXPECT_FLOAT_EQ(f.f2, 1.5f / 1.55f);  // mass above t2 = 0.4 over all mass
  const VisibilityFeatures zero = visibility_features(cv::Mat::zeros(4, 4, CV_32F), 0.4f);
  EXPECT_EQ(zero.f1, 0.0f);
  EXPECT_EQ(zero.f2, 0.0f);
  EXPECT_THROW(visibility_features(cv::Mat(), 0.4f), std::invalid_argument);
}

}  // namespace
}  // namespace shr
