// A map becomes a point: DARK's sub-pixel peak against Gaussians placed at known sub-pixel
// positions, and the cases where it must keep the argmax's cell.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "shr/data/map_peak.h"

namespace shr {
namespace {

// A Gaussian bump of width `sigma` at (x, y) on a `side` map, as the training targets are.
cv::Mat gaussian_map(float x, float y, float sigma = 1.5f, int side = 80, float height = 1.0f) {
  cv::Mat m(side, side, CV_32F);
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c)
      m.at<float>(r, c) = height * std::exp(-0.5f * ((c - x) * (c - x) + (r - y) * (r - y)) / (sigma * sigma));
  return m;
}

TEST(MapPeak, FindsGaussianPeaksAtSubPixelPositions) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> where(3.0f, 76.0f);
  double argmax_error = 0, dark_error = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2f truth(where(rng), where(rng));
    const cv::Mat m = gaussian_map(truth.x(), truth.y());
    const float dark = (map_peak(m) - truth).norm();
    EXPECT_LT(dark, 0.05f) << "peak at " << truth.transpose();
    dark_error += dark;
    argmax_error += (map_peak(m, {PeakMethod::argmax, 1.5f}) - truth).norm();
  }
  // The argmax's rounding: ~0.38 cell on average for uniformly placed peaks.
  EXPECT_GT(argmax_error / 200, 0.3);
  EXPECT_LT(dark_error / 200, 0.02);
}

TEST(MapPeak, ModulationAtAnotherSigmaStillFindsThePeak) {
  // A broader or narrower peak than the modulation expects (the synthetic world's maps are
  // 1.3-1.8 map pixels wide): still well inside a tenth of a cell.
  for (float width : {1.0f, 2.5f}) {
    const Eigen::Vector2f truth(40.3f, 21.8f);
    EXPECT_LT((map_peak(gaussian_map(truth.x(), truth.y(), width)) - truth).norm(), 0.1f) << width;
  }
}

TEST(MapPeak, ArgmaxKeepsTheMaximumPixel) {
  const cv::Mat m = gaussian_map(10.4f, 60.6f);
  EXPECT_EQ(map_peak(m, {PeakMethod::argmax, 1.5f}), Eigen::Vector2f(10, 61));
}

TEST(MapPeak, AFlatMapKeepsTheArgmax) {
  for (float level : {0.0f, 0.5f, -1.0f}) {
    const cv::Mat m(80, 80, CV_32F, cv::Scalar(level));
    EXPECT_EQ(map_peak(m), Eigen::Vector2f(0, 0)) << level;  // minMaxLoc's first maximum
  }
}

TEST(MapPeak, TwoPeaksNeverJumpOutsideTheCell) {
  // Two equal peaks two pixels apart, and two far apart: the point stays within half a
  // pixel of the argmax along each axis, never between the peaks.
  for (float gap : {2.0f, 30.0f}) {
    const cv::Mat m = gaussian_map(20.0f, 40.0f) + gaussian_map(20.0f + gap, 40.0f);
    cv::Point p;
    cv::minMaxLoc(m, nullptr, nullptr, nullptr, &p);
    const Eigen::Vector2f peak = map_peak(m);
    EXPECT_LE(std::abs(peak.x() - p.x), 0.5f) << gap;
    EXPECT_LE(std::abs(peak.y() - p.y), 0.5f) << gap;
  }
  // Far apart, each peak is its own quadratic: the first is found exactly.
  const cv::Mat far = gaussian_map(20.3f, 40.0f) + gaussian_map(50.0f, 40.0f, 1.5f, 80, 0.9f);
  EXPECT_NEAR(map_peak(far).x(), 20.3f, 0.05f);
}

TEST(MapPeak, PeaksAtTheBorderStayInTheirCell) {
  // On the border (and half a pixel beyond it): the step is bounded by the cell, and a peak
  // inside the map along the other axis is still refined.
  const struct {
    float x, y;
  } cases[] = {{0.3f, 40.2f}, {-0.4f, 79.3f}, {79.0f, 0.0f}, {1.2f, 33.7f}};
  for (const auto& c : cases) {
    const cv::Mat m = gaussian_map(c.x, c.y);
    cv::Point p;
    cv::minMaxLoc(m, nullptr, nullptr, nullptr, &p);
    const Eigen::Vector2f peak = map_peak(m);
    EXPECT_LE(std::abs(peak.x() - p.x), 0.5f) << c.x << "," << c.y;
    EXPECT_LE(std::abs(peak.y() - p.y), 0.5f) << c.x << "," << c.y;
    if (c.y > 1 && c.y < 78) EXPECT_NEAR(peak.y(), c.y, 0.05f) << c.x << "," << c.y;
  }
}

TEST(MapPeak, ANonFiniteNeighbourhoodKeepsTheArgmax) {
  cv::Mat m = gaussian_map(30.4f, 30.4f);
  m.at<float>(30, 31) = std::numeric_limits<float>::quiet_NaN();
  const Eigen::Vector2f peak = map_peak(m);
  EXPECT_TRUE(peak.allFinite());
  EXPECT_LE((peak - Eigen::Vector2f(30, 30)).cwiseAbs().maxCoeff(), 0.5f);
}

TEST(MapPeak, MapPeaksAreInImagePixels) {
  ConfidenceMaps maps;
  maps.maps = {gaussian_map(10.25f, 20.5f), gaussian_map(70.0f, 5.75f)};
  maps.map_to_image << 2, 0, 100, 0, 2, 50;  // twice the map's scale, shifted
  const Eigen::Matrix2Xf p = map_peaks(maps);
  EXPECT_NEAR(p(0, 0), 120.5f, 0.1f);
  EXPECT_NEAR(p(1, 0), 91.0f, 0.1f);
  EXPECT_NEAR(p(0, 1), 240.0f, 0.1f);
  EXPECT_NEAR(p(1, 1), 61.5f, 0.1f);
}

TEST(MapPeak, MethodsAreNamed) {
  EXPECT_EQ(peak_method_from_name("dark"), PeakMethod::dark);
  EXPECT_EQ(peak_method_from_name(peak_method_name(PeakMethod::argmax)), PeakMethod::argmax);
  EXPECT_THROW(peak_method_from_name("soft-argmax"), std::invalid_argument);
}

}  // namespace
}  // namespace shr
