#include "shr/registration/visibility_features.h"

#include <stdexcept>

namespace shr {

VisibilityFeatures visibility_features(const cv::Mat& map, float t2, float epsilon1) {
  if (map.empty() || map.type() != CV_32F) {
    throw std::invalid_argument("visibility features need a non-empty float confidence map");
  }
  double theta_a = 0;
  cv::minMaxLoc(map, nullptr, &theta_a);
  VisibilityFeatures f;
  const float t1 = epsilon1 * static_cast<float>(theta_a);
  double above_t1 = 0, u1 = 0, u2 = 0;
  for (int y = 0; y < map.rows; ++y) {
    const float* row = map.ptr<float>(y);
    for (int x = 0; x < map.cols; ++x) {
      const float v = row[x];
      above_t1 += v > t1;
      if (v > t2) u1 += v;
      u2 += v;
    }
  }
  if (theta_a > 0) f.f1 = static_cast<float>(above_t1 / static_cast<double>(map.total()));
  if (u2 > 0) f.f2 = static_cast<float>(u1 / u2);
  return f;
}

}  // namespace shr
