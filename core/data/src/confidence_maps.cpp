#include "shr/data/confidence_maps.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

namespace shr {

Eigen::Vector2f ConfidenceMaps::to_image(const Eigen::Vector2f& map_point) const {
  return map_to_image.leftCols<2>() * map_point + map_to_image.col(2);
}

Eigen::Vector2f ConfidenceMaps::to_map(const Eigen::Vector2f& image_point) const {
  return map_to_image.leftCols<2>().inverse() * (image_point - map_to_image.col(2));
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

float sample_bilinear(const cv::Mat& map, const Eigen::Vector2f& p) {
  if (!(p.x() > -1.0f && p.y() > -1.0f && p.x() < map.cols && p.y() < map.rows)) return 0.0f;
  const int x0 = static_cast<int>(std::floor(p.x())), y0 = static_cast<int>(std::floor(p.y()));
  const float ax = p.x() - x0, ay = p.y() - y0;
  const auto at = [&](int x, int y) {
    return x < 0 || y < 0 || x >= map.cols || y >= map.rows ? 0.0f : map.at<float>(y, x);
  };
  return (1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x0 + 1, y0)) +
         ay * ((1 - ax) * at(x0, y0 + 1) + ax * at(x0 + 1, y0 + 1));
}

Eigen::Matrix2Xf polyline_points(const Eigen::Matrix<float, 2, 3>& map_to_image,
                                 const Eigen::Matrix2Xf& image_polyline, float step) {
  if (image_polyline.cols() == 0) return Eigen::Matrix2Xf(2, 0);
  const Eigen::Matrix2f to_map = map_to_image.leftCols<2>().inverse();
  const Eigen::Matrix2Xf pts = to_map * (image_polyline.colwise() - map_to_image.col(2));
  std::vector<int> segments;
  int count = 1;
  for (Eigen::Index i = 0; i + 1 < pts.cols(); ++i) {
    const float length = (pts.col(i + 1) - pts.col(i)).norm();
    segments.push_back(std::max(1, static_cast<int>(std::ceil(length / std::max(step, 1e-3f)))));
    count += segments.back();
  }
  Eigen::Matrix2Xf out(2, count);
  out.col(0) = pts.col(0);
  int at = 1;
  for (Eigen::Index i = 0; i + 1 < pts.cols(); ++i) {
    const Eigen::Vector2f a = pts.col(i), b = pts.col(i + 1);
    const int n = segments[static_cast<size_t>(i)];
    for (int k = 1; k <= n; ++k) out.col(at++) = a + (b - a) * (static_cast<float>(k) / n);
  }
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
