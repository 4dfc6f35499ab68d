#include "shr/registration/policy_network.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "shr/data/npy.h"
#include "test_support.h"

namespace shr {
namespace {

float sigmoid(float x) { return 1 / (1 + std::exp(-x)); }

// input 2 → one FC of 1 → LSTM of 1 → 4 logits, every weight set by hand.
PolicyNetworkWeights tiny() {
  PolicyArchitecture a;
  a.input = 2, a.hidden = 1, a.fc_layers = 1, a.leaky_slope = 0.1f;
  PolicyNetworkWeights w = PolicyNetworkWeights::initial(a, 0);
  w.fc_weight[0] << 1.0f, -2.0f;
  w.fc_bias[0] << 0.5f;
  w.lstm_weight_ih << 0.3f, -0.2f, 0.7f, 0.4f;  // gates i, f, g, o
  w.lstm_weight_hh << 0.1f, 0.2f, -0.3f, 0.5f;
  w.lstm_bias_ih << 0.0f, 0.1f, 0.0f, -0.1f;
  w.lstm_bias_hh << 0.05f, 0.0f, 0.02f, 0.0f;
  w.out_weight << 1.0f, -1.0f, 2.0f, 0.0f;
  w.out_bias << 0.0f, 0.1f, -0.2f, 0.3f;
  return w;
}

TEST(PolicyNetwork, HasThePapersArchitectureAndParameterCount) {
  const PolicyNetworkWeights w = PolicyNetworkWeights::initial({}, 1);
  // fc 544→64, 64→64, 64→64; LSTM 64 (4 gates, input and hidden weights, two biases); 64→4.
  const size_t expected = (544 * 64 + 64) + 2 * (64 * 64 + 64) + 2 * (256 * 64) + 2 * 256 +
                          (4 * 64 + 4);
  EXPECT_EQ(w.parameter_count(), expected);
  EXPECT_EQ(w.tensor_shapes().front().first, "fc0.weight");
  EXPECT_EQ(w.tensor_shapes().front().second, (std::vector<int>{64, 544}));
  EXPECT_EQ(w.tensor_shapes()[7].second, (std::vector<int>{256, 64}));  // lstm.weight_hh_l0
  // PyTorch's default initialisation bound: 1/sqrt(fan_in).
  EXPECT_LE(w.fc_weight[0].cwiseAbs().maxCoeff(), 1 / std::sqrt(544.0f));
  EXPECT_GT(w.fc_weight[0].cwiseAbs().maxCoeff(), 0.9f / std::sqrt(544.0f));
}

TEST(PolicyNetwork, StepsTheLstmAsWorkedByHand) {
  PolicyNetwork net(tiny());
  // Step 1, x = (1, 0.25): fc = 1 - 0.5 + 0.5 = 1 (positive, kept); h0 = c0 = 0.
  float x = 1.0f, h = 0, c = 0;
  const auto lstm = [&](float in) {
    const float i = sigmoid(0.3f * in + 0.1f * h + 0.05f);
    const float f = sigmoid(-0.2f * in + 0.2f * h + 0.1f);
    const float g = std::tanh(0.7f * in - 0.3f * h + 0.02f);
    const float o = sigmoid(0.4f * in + 0.5f * h - 0.1f);
    c = f * c + i * g;
    h = o * std::tanh(c);
  };
  lstm(x);
  Eigen::Vector4f expected(h, -h + 0.1f, 2 * h - 0.2f, 0.3f);
  Eigen::VectorXf s(2);
  s << 1.0f, 0.25f;
  EXPECT_TRUE(net.step_logits(s).isApprox(expected, 1e-6f));
  // Step 2, x = (0, 1): fc = -2 + 0.5 = -1.5, leaky: -0.15; the LSTM carries h and c.
  s << 0.0f, 1.0f;
  x = -0.15f;
  lstm(x);
  expected << h, -h + 0.1f, 2 * h - 0.2f, 0.3f;
  EXPECT_TRUE(net.step_logits(s).isApprox(expected, 1e-6f));
  // reset() starts a run afresh: the first step again.
  net.reset();
  s << 1.0f, 0.25f;
  h = c = 0;
  lstm(1.0f);
  EXPECT_NEAR(net.step_logits(s)[0], h, 1e-6f);
}

TEST(PolicyNetwork, SoftmaxIsAProbabilityAndStableForLargeLogits) {
  const auto p = softmax(Eigen::Vector4f(1000, 1000, 0, -1000));
  EXPECT_NEAR(p[0], 0.5f, 1e-6f);
  EXPECT_NEAR(p[1], 0.5f, 1e-6f);
  EXPECT_NEAR(p[2] + p[3], 0.0f, 1e-6f);
  const auto q = softmax(Eigen::Vector4f(0, std::log(3.0f), 0, 0));
  EXPECT_NEAR(q[1], 0.5f, 1e-6f);
}

TEST(PolicyNetwork, RefusesAStateOfTheWrongSize) {
  PolicyNetwork net(PolicyNetworkWeights::initial({}, 1));
  EXPECT_EQ(test::error_message([&] { net.step(Eigen::VectorXf::Zero(543)); }),
            "policy network: state has 543 values, the network takes 544");
}

PolicySet three_networks() {
  PolicySet set;
  set.sp_fps = {6, 11, 18};
  for (uint64_t k = 0; k < 3; ++k) set.networks.push_back(PolicyNetworkWeights::initial({}, k));
  set.provenance = R"({"trained_by":"test"})";
  return set;
}

// The weights file a policy file names.
std::filesystem::path weights_of(const std::filesystem::path& json_path) {
  std::ifstream in(json_path);
  return json_path.parent_path() / nlohmann::json::parse(in).at("weights").get<std::string>();
}

TEST(PolicySetFile, RoundTripsExactly) {
  const auto dir = test::scratch_dir();
  const PolicySet set = three_networks();
  save_policy_set((dir / "p.json").string(), set);
  const std::filesystem::path weights = weights_of(dir / "p.json");
  EXPECT_TRUE(std::regex_match(weights.filename().string(), std::regex("p\\.[0-9a-f]{16}\\.npy")))
      << weights;
  const PolicySet back = load_policy_set((dir / "p.json").string());
  EXPECT_EQ(back.sp_fps, set.sp_fps);
  ASSERT_EQ(back.networks.size(), 3u);
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(back.networks[k].flatten(), set.networks[k].flatten());
  EXPECT_NE(back.provenance.find("\"trained_by\":\"test\""), std::string::npos);
  // numpy's view of the weights: [networks, parameters], row-major tensors in manifest order.
  const NpyArray a = read_npy(weights.string());
  ASSERT_EQ(a.shape, (std::vector<size_t>{3, set.networks[0].parameter_count()}));
  EXPECT_EQ(a.data[1], set.networks[0].fc_weight[0](0, 1));  // fc0.weight[0][1]
}

TEST(PolicySetFile, BadFilesAreNamedWithTheirProblem) {
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "p.json").string();
  EXPECT_EQ(test::error_message([&] { load_policy_set(path); }),
            path + ": cannot open policy file");
  test::write_text(path, R"({"format": "shr-sample", "version": 1})");
  EXPECT_NE(test::error_message([&] { load_policy_set(path); })
                .find(path + ": field 'format' is not \"shr-policy\""),
            std::string::npos);
  save_policy_set(path, three_networks());
  const std::string weights = weights_of(path).string();
  std::filesystem::remove(weights);
  EXPECT_NE(test::error_message([&] { load_policy_set(path); }).find(weights), std::string::npos);
  // Weights of the wrong size for the architecture.
  write_npy(weights, {{3, 10}, std::vector<float>(30, 0.0f)});
  EXPECT_NE(test::error_message([&] { load_policy_set(path); })
                .find("expected 3 x 76740 weights for this architecture"),
            std::string::npos);
  // A NaN weight.
  NpyArray nan{{3, 76740}, std::vector<float>(3 * 76740, 0.0f)};
  nan.data[5] = std::nanf("");
  write_npy(weights, nan);
  EXPECT_NE(test::error_message([&] { load_policy_set(path); }).find("non-finite"),
            std::string::npos);
}

TEST(PolicySetFile, ASaveReplacesTheWeightsItsManifestNames) {
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "p.json").string();
  write_npy((dir / "p.npy").string(), {{1}, {0.0f}});  // the name saves used to give them
  PolicySet set = three_networks();
  save_policy_set(path, set);
  const std::filesystem::path first = weights_of(path);
  save_policy_set(path, set);  // the same bytes: the same file
  EXPECT_EQ(weights_of(path), first);
  set.networks[1].out_bias[2] += 1;
  save_policy_set(path, set);
  const std::filesystem::path second = weights_of(path);
  EXPECT_NE(second, first);
  EXPECT_EQ(load_policy_set(path).networks[1].out_bias[2], set.networks[1].out_bias[2]);
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::directory_iterator(dir)) left.push_back(e.path().filename());
  std::sort(left.begin(), left.end());
  std::vector<std::string> expected{"p.json", second.filename().string()};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(left, expected)
      << "the weights of earlier saves are removed";
}

TEST(NetworkPolicy, TakesTheMostLikelyActionAndRecordsTheProbabilities) {
  PolicySet set = three_networks();
  set.networks[1].out_weight.setZero();
  set.networks[1].out_bias << 0, 0, 0, 2;  // "right" most likely
  NetworkPolicy policy(set, {6, 11, 18});
  policy.begin(1);
  const Eigen::VectorXf state = Eigen::VectorXf::Zero(kStateSize);
  const std::function<float(Action)> no_look = [](Action) -> float {
    ADD_FAILURE() << "a network does not look ahead";
    return 0;
  };
  std::mt19937_64 rng(1);
  const PolicyDecision d = policy.decide({state, no_look}, rng);
  EXPECT_EQ(d.action, Action::Right);
  const float e2 = std::exp(2.0f);
  EXPECT_NEAR(d.probabilities[3], e2 / (3 + e2), 1e-6f);
}

TEST(NetworkPolicy, SamplingFollowsTheProbabilities) {
  PolicySet set = three_networks();
  set.networks[0].out_weight.setZero();
  set.networks[0].out_bias << std::log(1.0f), std::log(3.0f), -100, -100;  // 1/4 up, 3/4 down
  NetworkPolicy policy(set, {6, 11, 18}, NetworkPolicy::Mode::Sample);
  const Eigen::VectorXf state = Eigen::VectorXf::Zero(kStateSize);
  const std::function<float(Action)> none = [](Action) { return 0.0f; };
  std::mt19937_64 rng(3);
  int down = 0;
  policy.begin(0);
  for (int i = 0; i < 4000; ++i) down += policy.decide({state, none}, rng).action == Action::Down;
  EXPECT_NEAR(down / 4000.0, 0.75, 0.03);
}

TEST(NetworkPolicy, NeedsANetworkForEverySp) {
  EXPECT_EQ(test::error_message([] { NetworkPolicy(three_networks(), {6, 12}); }),
            "policy set has no network for the SP at FP 12");
}

}  // namespace
}  // namespace shr
