#include "shr/data/confidence_maps.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "shr/common/limits.h"

namespace shr {

Eigen::Vector2f ConfidenceMaps::to_image(const Eigen::Vector2f& map_point) const {
  return map_to_image.leftCols<2>() * map_point + map_to_image.col(2);
}

Eigen::Vector2f ConfidenceMaps::to_map(const Eigen::Vector2f& image_point) const {
  return ImageToMap(map_to_image)(image_point);
}

cv::Mat ConfidenceMaps::sum() const {
  cv::Mat total = cv::Mat::zeros(size(), CV_32F);
  for (const cv::Mat& m : maps) total += m;
  return total;
}

cv::Mat ConfidenceMaps::maximum() const {
  if (maps.empty()) return {};
  cv::Mat top = maps.front().clone();
  for (const cv::Mat& m : maps) top = cv::max(top, m);
  return top;
}

void ConfidenceMaps::validate(const std::string& what, int expected_count) const {
  if (count() != expected_count) {
    throw std::invalid_argument(what + ": " + std::to_string(count()) + " maps, expected " +
                                std::to_string(expected_count));
  }
  const cv::Size side = size();
  if (side.width > limits::kMaxMapSide || side.height > limits::kMaxMapSide) {
    throw std::invalid_argument(what + ": maps of " + std::to_string(side.width) + "x" +
                                std::to_string(side.height) + " pixels; at most " +
                                std::to_string(limits::kMaxMapSide) + " a side are read");
  }
  for (int k = 0; k < count(); ++k) {
    const cv::Mat& m = maps[k];
    if (m.type() != CV_32F || m.size() != size() || m.empty()) {
      throw std::invalid_argument(what + ": map " + std::to_string(k) +
                                  " is not a float map of the others' size");
    }
    if (!cv::checkRange(m)) {
      throw std::invalid_argument(what + ": map " + std::to_string(k) + " holds NaN or Inf");
    }
  }
  if (!map_to_image.allFinite() || std::abs(map_to_image.leftCols<2>().determinant()) < 1e-9f) {
    throw std::invalid_argument(what + ": the map-to-image transform is singular or not finite");
  }
}

ConfidenceMaps ConfidenceMaps::blurred(float sigma) const {
  ConfidenceMaps out;
  out.map_to_image = map_to_image;
  for (const cv::Mat& m : maps) {
    cv::Mat b;
    if (sigma > 0) {
      cv::GaussianBlur(m, b, cv::Size(0, 0), sigma, sigma, cv::BORDER_CONSTANT);
    } else {
      b = m.clone();
    }
    out.maps.push_back(b);
  }
  return out;
}

namespace detail {

// The taps past the map's edge read 0 (the maps' border is zero, as their blur's).
float sample_bilinear_at_edge(const cv::Mat& map, int x0, int y0, float ax, float ay) {
  const auto at = [&](int x, int y) {
    return x < 0 || y < 0 || x >= map.cols || y >= map.rows ? 0.0f : map.at<float>(y, x);
  };
  return bilinear(ax, ay, at(x0, y0), at(x0 + 1, y0), at(x0, y0 + 1), at(x0 + 1, y0 + 1));
}

}  // namespace detail

Eigen::Matrix2Xf polyline_points(const Eigen::Matrix<float, 2, 3>& map_to_image,
                                 const Eigen::Matrix2Xf& image_polyline, float step) {
  std::vector<Eigen::Vector2f> points;
  for_each_polyline_point(map_to_image, image_polyline, step,
                          [&](const Eigen::Vector2f& p) { points.push_back(p); });
  Eigen::Matrix2Xf out(2, static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = points[i];
  return out;
}

Eigen::Matrix<float, 2, 3> covering_transform(const cv::Size& map, const cv::Size& image) {
  // Map pixel edges [-0.5, W - 0.5] onto image pixel edges [-0.5, w - 0.5].
  const float sx = static_cast<float>(image.width) / map.width;
  const float sy = static_cast<float>(image.height) / map.height;
  Eigen::Matrix<float, 2, 3> a;
  a << sx, 0, 0.5f * (sx - 1), 0, sy, 0.5f * (sy - 1);
  return a;
}

}  // namespace shr
