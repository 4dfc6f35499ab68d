// The spread of a set of values, as a boxplot draws it (the paper's Fig. 5 and 7) and a
// report's JSON summary records it.
//
// Choices (the paper does not say how its boxplots are drawn): quartiles by linear
// interpolation between order statistics (type 7 of Hyndman and Fan, R's and NumPy's
// default); whiskers at the furthest values within 1.5 interquartile ranges of the box
// (Tukey's), values beyond them are outliers.
#pragma once

#include <utility>
#include <vector>

namespace shr {

struct BoxStatistics {
  int count = 0;
  float mean = 0;
  float q1 = 0, median = 0, q3 = 0;
  float low_whisker = 0, high_whisker = 0;  // the extreme values within 1.5 IQR of the box
  float min = 0, max = 0;
  std::vector<float> outliers;  // beyond the whiskers, ascending
};

// The q-quantile (q in [0, 1]) of `values` by linear interpolation; throws
// std::invalid_argument for an empty set, a NaN among the values, or q outside [0, 1].
float quantile(std::vector<float> values, float q);

// Throws std::invalid_argument for an empty set or a NaN among the values.
BoxStatistics box_statistics(const std::vector<float>& values);

// The statistics by the names files record them under (count, mean, q1, median, q3,
// low_whisker, high_whisker, min, max), in that order; the outliers are not among them.
std::vector<std::pair<const char*, float>> box_fields(const BoxStatistics& box);

}  // namespace shr
