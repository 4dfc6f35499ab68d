#include "data_parallel.h"

#include <gtest/gtest.h>

#include "ranks.h"

namespace shr {
namespace {

// A linear map's gradient on each rank's half of a batch, summed over 2 ranks, is the gradient
// of the whole batch's loss in one process.
TEST(DataParallel, SummedGradientsAreTheWholeBatchs) {
  torch::manual_seed(3);
  const torch::Tensor x = torch::randn({6, 5}), y = torch::randn({6, 2});
  torch::nn::Linear reference(5, 2);
  torch::nn::functional::mse_loss(reference->forward(x), y,
                                  torch::nn::functional::MSELossFuncOptions(torch::kSum))
      .backward();
  std::vector<torch::Tensor> grads(2);
  test::run_ranks(2, [&](const ProcessGroup& group) {
    torch::nn::Linear net(5, 2);
    {
      torch::NoGradGuard no_grad;
      net->weight.copy_(reference->weight), net->bias.copy_(reference->bias);
    }
    const torch::Tensor rows = torch::arange(group.rank(), 6, 2);  // rows 0, 2, 4 or 1, 3, 5
    torch::nn::functional::mse_loss(net->forward(x.index_select(0, rows)), y.index_select(0, rows),
                                    torch::nn::functional::MSELossFuncOptions(torch::kSum))
        .backward();
    detail::sum_gradients(group, net->parameters());
    grads[group.rank()] = net->weight.grad().clone();
  });
  EXPECT_TRUE(torch::allclose(grads[0], reference->weight.grad(), 1e-5, 1e-6));
  EXPECT_TRUE(torch::equal(grads[0], grads[1]));
}

// A parameter only one rank has a gradient for gets the sum on both; one no rank has a
// gradient for keeps none, so that the optimiser leaves it alone as in one process.
TEST(DataParallel, AGradientOnNoRankStaysUndefined) {
  std::vector<bool> first_defined(2), second_defined(2);
  std::vector<float> first(2);
  test::run_ranks(2, [&](const ProcessGroup& group) {
    torch::Tensor a = torch::zeros({1}, torch::requires_grad()), b = torch::zeros({1}, torch::requires_grad());
    if (group.rank() == 1) (3 * a).sum().backward();
    detail::sum_gradients(group, {a, b});
    first_defined[group.rank()] = a.grad().defined();
    second_defined[group.rank()] = b.grad().defined();
    first[group.rank()] = a.grad().defined() ? a.grad().item<float>() : 0;
  });
  EXPECT_EQ(first_defined, (std::vector<bool>{true, true}));
  EXPECT_EQ(first, (std::vector<float>{3, 3}));
  EXPECT_EQ(second_defined, (std::vector<bool>{false, false}));
}

TEST(DataParallel, RanksTakeRank0sValuesAndAverageStatistics) {
  std::vector<torch::Tensor> taken(2), averaged(2);
  test::run_ranks(2, [&](const ProcessGroup& group) {
    const torch::Tensor w = torch::full({3}, 1.0f + group.rank());
    const torch::Tensor s = torch::full({2}, 2.0f + 4 * group.rank());
    detail::take_rank0_values(group, {w}, "a test");
    detail::average(group, {s}, "a test");
    taken[group.rank()] = w, averaged[group.rank()] = s;
  });
  for (int r = 0; r < 2; ++r) {
    EXPECT_TRUE(torch::equal(taken[r], torch::full({3}, 1.0f))) << r;
    EXPECT_TRUE(torch::equal(averaged[r], torch::full({2}, 4.0f))) << r;
  }
}

}  // namespace
}  // namespace shr
