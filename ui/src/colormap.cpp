#include "shr/ui/colormap.h"

#include <algorithm>
#include <cmath>

namespace shr::ui {

namespace {

// Nine stops of matplotlib's "inferno", linearly interpolated.
constexpr std::array<std::array<float, 3>, 9> kStops{{{0.001f, 0.000f, 0.014f},
                                                      {0.110f, 0.047f, 0.290f},
                                                      {0.316f, 0.071f, 0.485f},
                                                      {0.509f, 0.134f, 0.459f},
                                                      {0.716f, 0.215f, 0.331f},
                                                      {0.895f, 0.344f, 0.169f},
                                                      {0.986f, 0.537f, 0.035f},
                                                      {0.976f, 0.769f, 0.184f},
                                                      {0.988f, 0.998f, 0.645f}}};

}  // namespace

std::array<uint8_t, 3> colormap(float t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * (kStops.size() - 1);
  const size_t i = std::min(static_cast<size_t>(t), kStops.size() - 2);
  const float a = t - static_cast<float>(i);
  std::array<uint8_t, 3> rgb{};
  for (int k = 0; k < 3; ++k) {
    rgb[k] =
        static_cast<uint8_t>(std::lround(255 * ((1 - a) * kStops[i][k] + a * kStops[i + 1][k])));
  }
  return rgb;
}

cv::Mat colorize(const cv::Mat& map, float lo, float hi) {
  cv::Mat rgba(map.size(), CV_8UC4);
  const float range = hi > lo ? hi - lo : 1.0f;
  for (int y = 0; y < map.rows; ++y) {
    for (int x = 0; x < map.cols; ++x) {
      const float t = std::clamp((map.at<float>(y, x) - lo) / range, 0.0f, 1.0f);
      const auto c = colormap(t);
      rgba.at<cv::Vec4b>(y, x) = {c[0], c[1], c[2],
                                  static_cast<uint8_t>(std::lround(255 * std::sqrt(t)))};
    }
  }
  return rgba;
}

}  // namespace shr::ui
