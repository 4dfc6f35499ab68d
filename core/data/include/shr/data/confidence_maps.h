// Confidence maps (the paper's H_a, H_b): K maps of one size, and the affine transform
// from map pixels to image pixels (both with the origin at the top-left pixel's centre).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace shr {

inline constexpr int kDefaultMapSize = 80;  // the paper's 80x80

// Image pixels to map pixels: the inverse of a map-to-image transform, taken once for the
// many points a score or τ maps (~600 a move).
struct ImageToMap {
  explicit ImageToMap(const Eigen::Matrix<float, 2, 3>& map_to_image)
      : linear(map_to_image.leftCols<2>().inverse()), origin(map_to_image.col(2)) {}
  Eigen::Vector2f operator()(const Eigen::Vector2f& image_point) const { return linear * (image_point - origin); }

  Eigen::Matrix2f linear;
  Eigen::Vector2f origin;
};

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
  // maps are larger than limits::kMaxMapSide a side, differ in size or type, hold NaN/Inf, or
  // the transform is singular.
  void validate(const std::string& what, int expected_count) const;
};

// Bilinear sample of a CV_32F map at a point in map pixels; 0 outside the map. Inline, with
// a fast path for the four taps inside the map: τ and the score sample ~600 times a move.
namespace detail {
inline float bilinear(float ax, float ay, float v00, float v10, float v01, float v11) {
  return (1 - ay) * ((1 - ax) * v00 + ax * v10) + ay * ((1 - ax) * v01 + ax * v11);
}
float sample_bilinear_at_edge(const cv::Mat& map, int x0, int y0, float ax, float ay);
}  // namespace detail
inline float sample_bilinear(const cv::Mat& map, const Eigen::Vector2f& p) {
  if (!(p.x() > -1.0f && p.y() > -1.0f && p.x() < map.cols && p.y() < map.rows)) return 0.0f;
  int x0 = static_cast<int>(p.x()), y0 = static_cast<int>(p.y());
  x0 -= x0 > p.x(), y0 -= y0 > p.y();  // floor (above -1) without a libm call
  const float ax = p.x() - x0, ay = p.y() - y0;
  if (x0 < 0 || y0 < 0 || x0 + 1 >= map.cols || y0 + 1 >= map.rows)
    return detail::sample_bilinear_at_edge(map, x0, y0, ax, ay);
  const float* r0 = map.ptr<float>(y0) + x0;
  const float* r1 = map.ptr<float>(y0 + 1) + x0;
  return detail::bilinear(ax, ay, r0[0], r0[1], r1[0], r1[1]);
}

// Where a polyline given in image pixels is sampled: its first vertex, then every `step` map
// pixels along each segment (ending on each vertex), in map pixels.
Eigen::Matrix2Xf polyline_points(const Eigen::Matrix<float, 2, 3>& map_to_image,
                                 const Eigen::Matrix2Xf& image_polyline, float step = 1.0f);

// The same points, each handed to `visit` as it is made (nothing stored: s3 samples ~60 of
// them at every hypothesis); at most kMaxPolylineSteps of them a segment.
inline constexpr float kMaxPolylineSteps = 65536.0f;
template <typename Polyline, typename Visit>
void for_each_polyline_point(const Eigen::Matrix<float, 2, 3>& map_to_image,
                             const Eigen::MatrixBase<Polyline>& image_polyline, float step,
                             Visit&& visit) {
  if (image_polyline.cols() == 0) return;
  const ImageToMap to_map(map_to_image);
  Eigen::Vector2f a = to_map(image_polyline.col(0));
  visit(a);
  for (Eigen::Index i = 0; i + 1 < image_polyline.cols(); ++i) {
    const Eigen::Vector2f b = to_map(image_polyline.col(i + 1));
    const float length = (b - a).norm();
    // Clamped as a float, before the conversion: a point far outside the map (any finite
    // input) must not overflow int, nor make billions of samples; kMaxPolylineSteps is
    // hundreds of times an 80x80 map's diagonal.
    const float steps = std::ceil(length / std::max(step, 1e-3f));
    const int n = steps >= 1 ? static_cast<int>(std::min(steps, kMaxPolylineSteps)) : 1;
    for (int k = 1; k <= n; ++k) visit(Eigen::Vector2f(a + (b - a) * (static_cast<float>(k) / n)));
    a = b;
  }
}

// The transform of maps of `map` size covering an image of `image` size edge to edge.
Eigen::Matrix<float, 2, 3> covering_transform(const cv::Size& map, const cv::Size& image);

}  // namespace shr
