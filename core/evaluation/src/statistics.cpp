#include "shr/evaluation/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace shr {

namespace {

std::vector<float> sorted_values(std::vector<float> values) {
  if (values.empty()) throw std::invalid_argument("statistics of an empty set of values");
  if (std::any_of(values.begin(), values.end(), [](float v) { return std::isnan(v); }))
    throw std::invalid_argument("statistics of values with a NaN among them");
  std::sort(values.begin(), values.end());
  return values;
}

// The q-quantile of sorted values (type 7).
float sorted_quantile(const std::vector<float>& v, float q) {
  const double at = q * (v.size() - 1.0);
  const size_t below = static_cast<size_t>(std::floor(at));
  const size_t above = std::min(below + 1, v.size() - 1);
  return static_cast<float>(v[below] + (at - below) * (v[above] - v[below]));
}

}  // namespace

float quantile(std::vector<float> values, float q) {
  if (!(q >= 0 && q <= 1)) throw std::invalid_argument("a quantile outside [0, 1]");
  return sorted_quantile(sorted_values(std::move(values)), q);
}

BoxStatistics box_statistics(const std::vector<float>& values) {
  const std::vector<float> v = sorted_values(values);
  BoxStatistics b;
  b.count = static_cast<int>(v.size());
  b.mean = static_cast<float>(std::accumulate(v.begin(), v.end(), 0.0) / v.size());
  b.q1 = sorted_quantile(v, 0.25f), b.median = sorted_quantile(v, 0.5f), b.q3 = sorted_quantile(v, 0.75f);
  b.min = v.front(), b.max = v.back();
  const float reach = 1.5f * (b.q3 - b.q1);
  b.low_whisker = b.q1, b.high_whisker = b.q3;
  for (float x : v) {
    if (x < b.q1 - reach || x > b.q3 + reach) {
      b.outliers.push_back(x);
    } else {
      b.low_whisker = std::min(b.low_whisker, x), b.high_whisker = std::max(b.high_whisker, x);
    }
  }
  return b;
}

std::vector<std::pair<const char*, float>> box_fields(const BoxStatistics& b) {
  return {{"count", static_cast<float>(b.count)}, {"mean", b.mean}, {"q1", b.q1}, {"median", b.median},
          {"q3", b.q3}, {"low_whisker", b.low_whisker}, {"high_whisker", b.high_whisker}, {"min", b.min},
          {"max", b.max}};
}

}  // namespace shr
