#include "shr/evaluation/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace shr {
namespace {

TEST(Statistics, QuantilesInterpolateBetweenOrderStatistics) {
  // 1..5 in any order: type-7 quartiles are 2, 3 and 4; the 0.1-quantile is 1.4.
  const std::vector<float> v{5, 1, 4, 2, 3};
  EXPECT_FLOAT_EQ(quantile(v, 0.25f), 2.0f);
  EXPECT_FLOAT_EQ(quantile(v, 0.5f), 3.0f);
  EXPECT_FLOAT_EQ(quantile(v, 0.1f), 1.4f);
  EXPECT_FLOAT_EQ(quantile(v, 0.0f), 1.0f);
  EXPECT_FLOAT_EQ(quantile(v, 1.0f), 5.0f);
  EXPECT_FLOAT_EQ(quantile({7}, 0.75f), 7.0f);
}

TEST(Statistics, WhiskersStopAtOneAndAHalfInterquartileRanges) {
  // 1..8 and 100: q1 = 3, q3 = 7, so values beyond 7 + 6 = 13 are outliers.
  const BoxStatistics b = box_statistics({1, 2, 3, 4, 5, 6, 7, 8, 100});
  EXPECT_EQ(b.count, 9);
  EXPECT_FLOAT_EQ(b.q1, 3.0f);
  EXPECT_FLOAT_EQ(b.median, 5.0f);
  EXPECT_FLOAT_EQ(b.q3, 7.0f);
  EXPECT_FLOAT_EQ(b.low_whisker, 1.0f);
  EXPECT_FLOAT_EQ(b.high_whisker, 8.0f);
  ASSERT_EQ(b.outliers.size(), 1u);
  EXPECT_FLOAT_EQ(b.outliers[0], 100.0f);
  EXPECT_FLOAT_EQ(b.min, 1.0f);
  EXPECT_FLOAT_EQ(b.max, 100.0f);
  EXPECT_FLOAT_EQ(b.mean, 136.0f / 9.0f);
}

TEST(Statistics, ConstantValuesGiveADegenerateBox) {
  const BoxStatistics b = box_statistics({0.02f, 0.02f, 0.02f});
  EXPECT_FLOAT_EQ(b.q1, 0.02f);
  EXPECT_FLOAT_EQ(b.q3, 0.02f);
  EXPECT_FLOAT_EQ(b.low_whisker, 0.02f);
  EXPECT_FLOAT_EQ(b.high_whisker, 0.02f);
  EXPECT_TRUE(b.outliers.empty());
}

TEST(Statistics, EmptyOrNaNValuesAreRefused) {
  EXPECT_THROW(box_statistics({}), std::invalid_argument);
  EXPECT_THROW(box_statistics({1.0f, std::nanf("")}), std::invalid_argument);
  EXPECT_THROW(quantile({1.0f}, 1.5f), std::invalid_argument);
}

}  // namespace
}  // namespace shr
