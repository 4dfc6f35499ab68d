#include "shr/registration/policy_network.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <type_traits>

#include "shr/common/asset_dir.h"
#include "shr/common/atomic_file.h"
#include "shr/common/json_file.h"
#include "shr/common/limits.h"
#include "shr/common/tool_provenance.h"
#include "shr/common/load_once.h"
#include "shr/data/npy.h"

namespace shr {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr const char* kFormat = "shr-policy";
constexpr int kVersion = 1;

void fill_uniform(Eigen::MatrixXf& m, int rows, int cols, float bound, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(-bound, bound);
  m.resize(rows, cols);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r) m(r, c) = u(rng);
}

void fill_uniform(Eigen::VectorXf& v, int rows, float bound, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(-bound, bound);
  v.resize(rows);
  for (int r = 0; r < rows; ++r) v[r] = u(rng);
}

// The tensors of a network, in file order, as (name, matrix view) pairs.
template <typename Weights, typename Visit>
void for_each_tensor(Weights& w, Visit visit) {
  for (size_t l = 0; l < w.fc_weight.size(); ++l) {
    visit("fc" + std::to_string(l) + ".weight", w.fc_weight[l]);
    visit("fc" + std::to_string(l) + ".bias", w.fc_bias[l]);
  }
  visit("lstm.weight_ih_l0", w.lstm_weight_ih);
  visit("lstm.weight_hh_l0", w.lstm_weight_hh);
  visit("lstm.bias_ih_l0", w.lstm_bias_ih);
  visit("lstm.bias_hh_l0", w.lstm_bias_hh);
  visit("out.weight", w.out_weight);
  visit("out.bias", w.out_bias);
}

// PyTorch stores row-major; Eigen is column-major: copy element by element in (row, col).
template <typename M>
void write_row_major(const M& m, std::vector<float>& out) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) out.push_back(m(r, c));
}

template <typename M>
void read_row_major(M& m, const float*& data) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) m(r, c) = *data++;
}

PolicyNetworkWeights shaped(const PolicyArchitecture& a) {
  PolicyNetworkWeights w;
  w.arch = a;
  for (int l = 0; l < a.fc_layers; ++l) {
    w.fc_weight.emplace_back(a.hidden, l == 0 ? a.input : a.hidden);
    w.fc_bias.emplace_back(a.hidden);
  }
  w.lstm_weight_ih.resize(4 * a.hidden, a.hidden);
  w.lstm_weight_hh.resize(4 * a.hidden, a.hidden);
  w.lstm_bias_ih.resize(4 * a.hidden);
  w.lstm_bias_hh.resize(4 * a.hidden);
  w.out_weight.resize(kNumActions, a.hidden);
  w.out_bias.resize(kNumActions);
  return w;
}

void check_architecture(const PolicyArchitecture& a) {
  if (a.input < 1 || a.hidden < 1 || a.fc_layers < 1 || !(a.leaky_slope >= 0))
    throw std::invalid_argument("policy network: input, hidden and fc_layers must be positive");
}

}  // namespace

PolicyNetworkWeights PolicyNetworkWeights::initial(const PolicyArchitecture& a, uint64_t seed) {
  check_architecture(a);
  std::mt19937_64 rng(seed);
  PolicyNetworkWeights w = shaped(a);
  for (int l = 0; l < a.fc_layers; ++l) {
    const float bound = 1.0f / std::sqrt(static_cast<float>(w.fc_weight[l].cols()));
    fill_uniform(w.fc_weight[l], a.hidden, static_cast<int>(w.fc_weight[l].cols()), bound, rng);
    fill_uniform(w.fc_bias[l], a.hidden, bound, rng);
  }
  const float lstm = 1.0f / std::sqrt(static_cast<float>(a.hidden));
  fill_uniform(w.lstm_weight_ih, 4 * a.hidden, a.hidden, lstm, rng);
  fill_uniform(w.lstm_weight_hh, 4 * a.hidden, a.hidden, lstm, rng);
  fill_uniform(w.lstm_bias_ih, 4 * a.hidden, lstm, rng);
  fill_uniform(w.lstm_bias_hh, 4 * a.hidden, lstm, rng);
  fill_uniform(w.out_weight, kNumActions, a.hidden, lstm, rng);
  fill_uniform(w.out_bias, kNumActions, lstm, rng);
  return w;
}

void PolicyNetworkWeights::check() const {
  check_architecture(arch);
  const PolicyNetworkWeights expected = shaped(arch);
  if (fc_weight.size() != expected.fc_weight.size() || fc_bias.size() != expected.fc_bias.size())
    throw std::invalid_argument("policy network: " + std::to_string(fc_weight.size()) +
                                " fully connected layers, the architecture says " +
                                std::to_string(arch.fc_layers));
  std::vector<std::pair<std::string, std::pair<Eigen::Index, Eigen::Index>>> want, have;
  for_each_tensor(expected, [&](const std::string& n, const auto& m) {
    want.push_back({n, {m.rows(), m.cols()}});
  });
  for_each_tensor(*this, [&](const std::string& n, const auto& m) {
    have.push_back({n, {m.rows(), m.cols()}});
  });
  for (size_t i = 0; i < want.size(); ++i) {
    if (want[i] != have[i])
      throw std::invalid_argument("policy network: tensor " + want[i].first + " is " +
                                  std::to_string(have[i].second.first) + "x" +
                                  std::to_string(have[i].second.second) + ", expected " +
                                  std::to_string(want[i].second.first) + "x" +
                                  std::to_string(want[i].second.second));
  }
}

std::vector<std::pair<std::string, std::vector<int>>> PolicyNetworkWeights::tensor_shapes() const {
  std::vector<std::pair<std::string, std::vector<int>>> shapes;
  for_each_tensor(*this, [&](const std::string& n, const auto& m) {
    if (std::is_same_v<std::decay_t<decltype(m)>, Eigen::VectorXf>) {
      shapes.push_back({n, {static_cast<int>(m.rows())}});
    } else {
      shapes.push_back({n, {static_cast<int>(m.rows()), static_cast<int>(m.cols())}});
    }
  });
  return shapes;
}

std::vector<float> PolicyNetworkWeights::flatten() const {
  std::vector<float> out;
  out.reserve(parameter_count());
  for_each_tensor(*this, [&](const std::string&, const auto& m) { write_row_major(m, out); });
  return out;
}

PolicyNetworkWeights PolicyNetworkWeights::unflatten(const PolicyArchitecture& a,
                                                     const float* data) {
  check_architecture(a);
  PolicyNetworkWeights w = shaped(a);
  for_each_tensor(w, [&](const std::string&, auto& m) { read_row_major(m, data); });
  return w;
}

size_t PolicyNetworkWeights::parameter_count() const {
  size_t n = 0;
  for_each_tensor(*this, [&](const std::string&, const auto& m) { n += m.size(); });
  return n;
}

PolicyNetwork::PolicyNetwork(PolicyNetworkWeights weights) : w_(std::move(weights)) {
  w_.check();
  // The LSTM's two products fused into one: [W_ih W_hh] [x; h] + (b_ih + b_hh).
  const int n = w_.arch.hidden;
  gate_weight_.resize(4 * n, 2 * n);
  gate_weight_ << w_.lstm_weight_ih, w_.lstm_weight_hh;
  gate_bias_ = w_.lstm_bias_ih + w_.lstm_bias_hh;
  layer_.resize(n);
  xh_.resize(2 * n);
  gates_.resize(4 * n);
  reset();
}

void PolicyNetwork::reset() {
  h_ = Eigen::VectorXf::Zero(w_.arch.hidden);
  c_ = Eigen::VectorXf::Zero(w_.arch.hidden);
}

namespace {

// Logistic sigmoid on a whole gate block (Eigen's vectorised exp).
template <typename A>
auto sigmoid(const A& x) {
  return (1.0f + (-x).exp()).inverse();
}

}  // namespace

// Runs at every move: no allocation (buffers sized once), array-wide activations.
Eigen::Vector4f PolicyNetwork::step_logits(const Eigen::VectorXf& state) {
  if (state.size() != w_.arch.input)
    throw std::invalid_argument("policy network: state has " + std::to_string(state.size()) +
                                " values, the network takes " + std::to_string(w_.arch.input));
  const float slope = w_.arch.leaky_slope;
  const int n = w_.arch.hidden;
  auto x = xh_.head(n);  // the last FC layer's output is the LSTM's input
  const size_t layers = w_.fc_weight.size();
  for (size_t l = 0; l < layers; ++l) {
    if (l == 0) {
      layer_.noalias() = w_.fc_weight[0] * state;
    } else {
      layer_.noalias() = w_.fc_weight[l] * x;
    }
    layer_ += w_.fc_bias[l];
    x.array() = (layer_.array() > 0).select(layer_.array(), slope * layer_.array());
  }
  xh_.tail(n) = h_;
  gates_.noalias() = gate_weight_ * xh_;
  gates_ += gate_bias_;
  const auto g = gates_.array();
  c_.array() = sigmoid(g.segment(n, n)) * c_.array() + sigmoid(g.segment(0, n)) * g.segment(2 * n, n).tanh();
  h_.array() = sigmoid(g.segment(3 * n, n)) * c_.array().tanh();
  Eigen::Vector4f logits;
  logits.noalias() = w_.out_weight * h_;
  return logits + w_.out_bias;
}

std::array<float, kNumActions> PolicyNetwork::step(const Eigen::VectorXf& state) {
  return softmax(step_logits(state));
}

std::array<float, kNumActions> softmax(const Eigen::Vector4f& logits) {
  const float top = logits.maxCoeff();
  std::array<float, kNumActions> p{};
  float sum = 0;
  for (int a = 0; a < kNumActions; ++a) sum += p[a] = std::exp(logits[a] - top);
  for (float& v : p) v /= sum;
  return p;
}

// ---- files ----

std::string default_policy_path() {
  return (fs::path(asset_dir()) / "policy" / "default.json").string();
}

std::shared_ptr<const PolicySet> maps_policy_set(const Sample& sample) {
  const std::string path = maps_provenance(sample, "policy");
  if (path.empty()) return nullptr;
  return load_once<PolicySet>(path, load_policy_set);
}

void save_policy_set(const std::string& json_path, const PolicySet& set) {
  if (set.networks.empty() || set.networks.size() != set.sp_fps.size())
    throw std::invalid_argument(json_path + ": a policy set needs one network per SP");
  const PolicyArchitecture& a = set.networks.front().arch;
  NpyArray array;
  array.shape = {set.networks.size(), set.networks.front().parameter_count()};
  for (const PolicyNetworkWeights& w : set.networks) {
    w.check();
    const std::vector<float> flat = w.flatten();
    if (flat.size() != array.shape[1])
      throw std::invalid_argument(json_path + ": the networks differ in architecture");
    array.data.insert(array.data.end(), flat.begin(), flat.end());
  }
  json tensors = json::array();
  for (const auto& [name, shape] : set.networks.front().tensor_shapes())
    tensors.push_back({{"name", name}, {"shape", shape}});
  json doc = {
      {"format", kFormat},
      {"version", kVersion},
      {"architecture",
       {{"input", a.input}, {"hidden", a.hidden}, {"fc_layers", a.fc_layers},
        {"activation", "leaky_relu"}, {"leaky_slope", a.leaky_slope}, {"recurrent", "lstm"},
        {"actions", {"up", "down", "left", "right"}}}},
      {"sp_fps", set.sp_fps},
      {"tensors", tensors},
      {"provenance", with_tool_provenance(set.provenance.empty() ? json::object() : json::parse(set.provenance))}};
  // The weights under a name of their own, then the manifest naming them: a save killed
  // half-way leaves the previous pair whole.
  write_described_file(
      json_path, ".npy", [&](const std::string& temporary) { write_npy(temporary, array); },
      [&](const std::string& weights) {
        doc["weights"] = weights;
        write_json_file(json_path, doc, 1);
      });
}

PolicySet load_policy_set(const std::string& json_path) {
  const JsonDocument doc = read_json_file(json_path, "policy file");
  const JsonValue root = doc.root();
  check_format(root, kFormat, kVersion);
  const JsonValue a = root.at("architecture");
  PolicyArchitecture arch;
  // Capped before shaped() allocates hidden x hidden matrices for them.
  arch.input = a.at("input").integer(1, limits::kMaxPolicyInput);
  arch.hidden = a.at("hidden").integer(1, limits::kMaxPolicyHidden);
  arch.fc_layers = a.at("fc_layers").integer(1, limits::kMaxPolicyLayers);
  arch.leaky_slope = a.at("leaky_slope").real();
  PolicySet set;
  set.sp_fps = root.at("sp_fps").integers();
  set.provenance = root.at("provenance").raw().dump();
  const fs::path weights = fs::path(json_path).parent_path() / root.at("weights").text();
  const NpyArray array = read_npy(weights.string());
  try {
    check_architecture(arch);
  } catch (const std::invalid_argument& e) {
    a.fail(std::string("is not valid (") + e.what() + ")");
  }
  const size_t per_network = shaped(arch).parameter_count();
  if (array.shape.size() != 2 || array.shape[0] != set.sp_fps.size() ||
      array.shape[1] != per_network)
    throw std::runtime_error(weights.string() + ": expected " + std::to_string(set.sp_fps.size()) +
                             " x " + std::to_string(per_network) +
                             " weights for this architecture");
  if (!std::all_of(array.data.begin(), array.data.end(), [](float v) { return std::isfinite(v); }))
    throw std::runtime_error(weights.string() + ": holds non-finite weights");
  for (size_t k = 0; k < set.sp_fps.size(); ++k)
    set.networks.push_back(
        PolicyNetworkWeights::unflatten(arch, array.data.data() + k * per_network));
  return set;
}

// ---- the policy ----

NetworkPolicy::NetworkPolicy(const PolicySet& set, const std::vector<int>& sp_fps, Mode mode)
    : mode_(mode) {
  for (int fp : sp_fps) {
    const auto it = std::find(set.sp_fps.begin(), set.sp_fps.end(), fp);
    if (it == set.sp_fps.end())
      throw std::invalid_argument("policy set has no network for the SP at FP " +
                                  std::to_string(fp));
    networks_.emplace_back(set.networks[static_cast<size_t>(it - set.sp_fps.begin())]);
  }
}

void NetworkPolicy::begin(int sp) {
  if (sp < 0 || sp >= static_cast<int>(networks_.size()))
    throw std::invalid_argument("network policy: no SP " + std::to_string(sp));
  current_ = sp;
  networks_[sp].reset();
}

PolicyDecision NetworkPolicy::decide(const PolicyInput& input, std::mt19937_64& rng) {
  PolicyDecision d;
  d.probabilities = networks_[current_].step(input.state);
  if (mode_ == Mode::Sample) {
    std::discrete_distribution<int> pick(d.probabilities.begin(), d.probabilities.end());
    d.action = static_cast<Action>(pick(rng));
  } else {
    d.action = static_cast<Action>(std::max_element(d.probabilities.begin(),
                                                    d.probabilities.end()) -
                                   d.probabilities.begin());
  }
  return d;
}

}  // namespace shr
