// Confidence maps (the paper's H_a, H_b): K maps of one size, and the affine transform
// from map pixels to image pixels (both with the origin at the top-left pixel's centre).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace shr {

inline constexpr int kDefaultMapSize = 80;  // the paper's 80x80

struct ConfidenceMaps {
  std::vector<cv::Mat> maps;  // CV_32F, all of one size
  Eigen::Matrix<float, 2, 3> map_to_image = Eigen::Matrix<float, 2, 3>::Identity();

  int count() const { return static_cast<int>(maps.size()); }
  cv::Size size() const { return maps.empty() ? cv::Size() : maps.front().size(); }

  Eigen::Vector2f to_image(const Eigen::Vector2f& map_point) const;
  Eigen::Vector2f to_map(const Eigen::Vector2f& image_point) const;

  cv::Mat sum() const;      // H^Σ: the pixel-wise sum of all maps
  cv::Mat maximum() const;  // the pixel-wise maximum (a view of all maps at once)

  // Every map blurred by a Gaussian of `sigma` map pixels (the score's tolerance).
  ConfidenceMaps blurred(float sigma) const;

  // Throws std::invalid_argument naming `what` when the count is not `expected_count`, the
  // maps differ in size or type, hold NaN/Inf, or the transform is singular.
  void validate(const std::string& what, int expected_count) const;
};

// Bilinear sample of a CV_32F map at a point in map pixels; 0 outside the map.
float sample_bilinear(const cv::Mat& map, const Eigen::Vector2f& map_point);

// Where a polyline given in image pixels is sampled: its first vertex, then every `step` map
// pixels along each segment (ending on each vertex), in map pixels.
Eigen::Matrix2Xf polyline_points(const Eigen::Matrix<float, 2, 3>& map_to_image,
                                 const Eigen::Matrix2Xf& image_polyline, float step = 1.0f);

// The transform of maps of `map` size covering an image of `image` size edge to edge.
Eigen::Matrix<float, 2, 3> covering_transform(const cv::Size& map, const cv::Size& image);

}  // namespace shr
