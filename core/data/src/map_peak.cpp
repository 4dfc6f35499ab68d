#include "shr/data/map_peak.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace shr {

namespace {

// The map convolved with a Gaussian of `kernel` (radius r; beyond the border the border's
// pixels repeat, so that a flat map stays flat), at the 3x3 pixels around `at`: only those
// nine values enter the Taylor step, so nothing else of the map is blurred.
std::array<float, 9> modulated_around(const cv::Mat& map, cv::Point at, const std::vector<float>& kernel) {
  const int r = static_cast<int>(kernel.size()) / 2;
  const auto clamped = [](int i, int n) { return std::clamp(i, 0, n - 1); };
  std::array<float, 9> out{};
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      double sum = 0;
      for (int v = -r; v <= r; ++v) {
        const float* row = map.ptr<float>(clamped(at.y + dy + v, map.rows));
        double line = 0;
        for (int u = -r; u <= r; ++u) line += kernel[u + r] * row[clamped(at.x + dx + u, map.cols)];
        sum += kernel[v + r] * line;
      }
      out[(dy + 1) * 3 + dx + 1] = static_cast<float>(sum);
    }
  return out;
}

std::vector<float> gaussian_kernel(float sigma) {
  const int r = std::max(1, static_cast<int>(std::ceil(3.0f * sigma)));
  std::vector<float> k(2 * r + 1);
  for (int i = -r; i <= r; ++i) k[i + r] = std::exp(-0.5f * static_cast<float>(i * i) / (sigma * sigma));
  return k;
}

// One Newton step on the log of the modulated map (its values `m` around the argmax): the
// offset of the quadratic's maximum, or zero where the neighbourhood is no maximum.
Eigen::Vector2f taylor_step(const std::array<float, 9>& m) {
  std::array<double, 9> l{};
  for (int i = 0; i < 9; ++i) l[i] = std::log(std::max(static_cast<double>(m[i]), 1e-10));
  const auto at = [&](int dx, int dy) { return l[(dy + 1) * 3 + dx + 1]; };
  const Eigen::Vector2d g(0.5 * (at(1, 0) - at(-1, 0)), 0.5 * (at(0, 1) - at(0, -1)));
  Eigen::Matrix2d h;
  h(0, 0) = at(1, 0) - 2 * at(0, 0) + at(-1, 0);
  h(1, 1) = at(0, 1) - 2 * at(0, 0) + at(0, -1);
  h(0, 1) = h(1, 0) = 0.25 * (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1));
  // Negative definite, or the point is no maximum of the quadratic (a flat map, a ridge).
  if (!(h(0, 0) < 0 && h.determinant() > 1e-12)) return Eigen::Vector2f::Zero();
  const Eigen::Vector2d step = -h.inverse() * g;
  if (!step.allFinite()) return Eigen::Vector2f::Zero();
  return step.cwiseMax(-0.5).cwiseMin(0.5).cast<float>();
}

}  // namespace

Eigen::Vector2f map_peak(const cv::Mat& map, const PeakDecoding& decoding) {
  cv::Point p;
  double top = 0;
  cv::minMaxLoc(map, nullptr, &top, nullptr, &p);
  const Eigen::Vector2f argmax(static_cast<float>(p.x), static_cast<float>(p.y));
  // A map that never rises above zero says nothing about where within its cell it peaks.
  if (decoding.method == PeakMethod::argmax || !(top > 0)) return argmax;
  return argmax + taylor_step(modulated_around(map, p, gaussian_kernel(decoding.sigma)));
}

Eigen::Matrix2Xf map_peaks(const ConfidenceMaps& maps, const PeakDecoding& decoding) {
  Eigen::Matrix2Xf out(2, maps.count());
  for (int k = 0; k < maps.count(); ++k) out.col(k) = maps.to_image(map_peak(maps.maps[k], decoding));
  return out;
}

const char* peak_method_name(PeakMethod method) { return method == PeakMethod::dark ? "dark" : "argmax"; }

PeakMethod peak_method_from_name(const std::string& name) {
  if (name == "dark") return PeakMethod::dark;
  if (name == "argmax") return PeakMethod::argmax;
  throw std::invalid_argument("peak decoding '" + name + "': expected dark or argmax");
}

}  // namespace shr
