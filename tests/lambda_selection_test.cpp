#include "shr/evaluation/lambda_selection.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shr {
namespace {

TEST(Ndcg, IsOneForThePerfectOrderAndKnownForTheReverse) {
  EXPECT_DOUBLE_EQ(ndcg({0.9f, 0.5f, 0.1f}, {0.01f, 0.02f, 0.03f}), 1.0);
  // Two hypotheses, the worse ranked first: gains (1, 0) → DCG = 0 + 1 / log2(3).
  EXPECT_NEAR(ndcg({0.1f, 0.9f}, {0.01f, 0.02f}), 1 / std::log2(3.0), 1e-12);
  EXPECT_EQ(ndcg({0.1f, 0.9f}, {0.02f, 0.02f}), -1);  // no ordering to learn
}

// Four hypotheses listed out of NRME order, so that ties (kept in list order) are wrong.
const std::vector<float> kNrme{3, 1, 4, 2};

TEST(BestMix, IsTheMiddleOfTheGridValuesThatOrderPerfectly) {
  // t·(-10 e) + (1 - t)·e = e (1 - 11 t) orders by NRME exactly when t > 1/11: t in 0.10..1.
  std::vector<float> a, b;
  for (float e : kNrme) a.push_back(-10 * e), b.push_back(e);
  EXPECT_NEAR(best_mix(a, b, kNrme), 0.55f, 1e-6f);
  EXPECT_EQ(best_mix(a, b, {1, 1, 1, 1}), -1.0f);
}

TEST(LambdaSelection, CombinesTheTwoStagesIntoWeightsThatSumToOne) {
  ImageHypotheses first, second;
  for (float e : kNrme) {
    first.push_back({-10 * e, 0, e, e});  // stage 1 as above: λ1* = 0.55
    // Stage 2: λ1* s1 + λ3* s3 = -e orders perfectly, s2 = e in reverse: a > 1/2, a = 0.755.
    second.push_back({-e, e, -e, e});
  }
  const LambdaSelection sel = select_lambda({first, first}, {second});
  EXPECT_NEAR(sel.stage1_lambda1, 0.55f, 1e-6f);
  EXPECT_NEAR(sel.stage2_share, 0.755f, 1e-6f);
  EXPECT_NEAR(sel.lambda1, 0.755f * 0.55f, 1e-6f);
  EXPECT_NEAR(sel.lambda3, 0.755f * 0.45f, 1e-6f);
  EXPECT_NEAR(sel.lambda2, 0.245f, 1e-6f);
  EXPECT_NEAR(sel.lambda1 + sel.lambda2 + sel.lambda3, 1.0f, 1e-6f);
  EXPECT_EQ(sel.stage1_images, 2);
  EXPECT_EQ(sel.stage2_images, 1);
  // The selected weights order better than the paper's on this data.
  EXPECT_GT(mean_ndcg({second}, sel.lambda1, sel.lambda2, sel.lambda3),
            mean_ndcg({second}, 0.21f, 0.60f, 0.19f));
}

TEST(LambdaSelection, NeedsImagesThatOrderTheirHypotheses) {
  const ImageHypotheses flat{{0.1f, 0.1f, 0.1f, 1}, {0.2f, 0.2f, 0.2f, 1}};
  EXPECT_THROW(select_lambda({flat}, {flat}), std::invalid_argument);
}

}  // namespace
}  // namespace shr
