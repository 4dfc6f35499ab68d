// The recurrent policy network of Section 3.4, one per SensiblePoint: τ (544 values) →
// three fully connected layers of 64 with Leaky-ReLU → an LSTM of 64 → 4 action logits →
// softmax. This is the dependency-free inference path (Eigen, no libtorch): the networks are
// trained in libtorch (policy_training.h) and run here with the same weights; a test checks
// that both agree to 1e-5.
//
// Files: NAME.json (format "shr-policy", version 1: the architecture, which FP each network's
// SP stands for, how the networks were trained) and the weights beside it as one flat float32
// .npy array, each network's tensors in the order the manifest lists them (PyTorch's names,
// shapes and LSTM gate order i, f, g, o), so numpy can read them too.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "shr/data/sample.h"
#include "shr/registration/policy.h"
#include "shr/registration/state_descriptor.h"

namespace shr {

struct PolicyArchitecture {
  int input = kStateSize;
  int hidden = 64;          // every layer, the LSTM's hidden state included (the paper)
  int fc_layers = 3;        // before the LSTM (the paper)
  float leaky_slope = 0.01f;  // PyTorch's default negative slope; the paper gives none
};

struct PolicyNetworkWeights {
  PolicyArchitecture arch;
  std::vector<Eigen::MatrixXf> fc_weight;  // out x in
  std::vector<Eigen::VectorXf> fc_bias;
  Eigen::MatrixXf lstm_weight_ih, lstm_weight_hh;  // 4H x in, 4H x H; gates i, f, g, o
  Eigen::VectorXf lstm_bias_ih, lstm_bias_hh;
  Eigen::MatrixXf out_weight;  // 4 x H
  Eigen::VectorXf out_bias;

  // Uniform(±1/√fan_in), PyTorch's default initialisation, from a seed.
  static PolicyNetworkWeights initial(const PolicyArchitecture& arch, uint64_t seed);
  // Throws std::invalid_argument naming the tensor whose shape does not fit `arch`.
  void check() const;
  // The tensors in file order, with PyTorch's parameter names.
  std::vector<std::pair<std::string, std::vector<int>>> tensor_shapes() const;
  std::vector<float> flatten() const;
  static PolicyNetworkWeights unflatten(const PolicyArchitecture& arch, const float* data);
  size_t parameter_count() const;
};

// One network with its LSTM state, stepped move by move.
class PolicyNetwork {
 public:
  explicit PolicyNetwork(PolicyNetworkWeights weights);
  void reset();  // a new run of T1 moves
  // The logits of the four actions for the state τ; advances the LSTM.
  Eigen::Vector4f step_logits(const Eigen::VectorXf& state);
  std::array<float, kNumActions> step(const Eigen::VectorXf& state);  // softmax of the logits
  const PolicyNetworkWeights& weights() const { return w_; }

 private:
  PolicyNetworkWeights w_;
  Eigen::MatrixXf gate_weight_;  // [W_ih W_hh], 4H x 2H
  Eigen::VectorXf gate_bias_;    // b_ih + b_hh
  Eigen::VectorXf h_, c_;
  Eigen::VectorXf layer_, xh_, gates_;  // buffers: an FC layer, [x; h], the gates
};

std::array<float, kNumActions> softmax(const Eigen::Vector4f& logits);

// The networks of all SPs, and what they were trained with.
struct PolicySet {
  std::vector<int> sp_fps;  // FP index of each network's SP
  std::vector<PolicyNetworkWeights> networks;
  std::string provenance;  // JSON object text: data, λ, epochs, seed, the command
};

// Throws std::runtime_error naming the file and the problem.
PolicySet load_policy_set(const std::string& json_path);
// Writes json_path and the weights beside it, NAME.<hash of the bytes>.npy, which the JSON
// names; the two change together (atomic_file.h: write_described_file), and the weights of
// the previous save are removed.
void save_policy_set(const std::string& json_path, const PolicySet& set);
// assets/policy/default.json: the shipped networks.
std::string default_policy_path();

// The policy networks trained on the maps of the sample's detector, which its maps'
// provenance names ({"maps": {"policy": PATH}}; loaded once per path), or null when it names
// none. Throws std::runtime_error when the named file does not load.
std::shared_ptr<const PolicySet> maps_policy_set(const Sample& sample);

// Picks each move with the network of the SP being moved: argmax of the softmax (the
// default: a trained network's most likely action, deterministic), or a sample from it (as
// in training).
class NetworkPolicy : public Policy {
 public:
  enum class Mode { Argmax, Sample };
  // Throws std::invalid_argument when the set has no network for some SP of `sp_fps`.
  NetworkPolicy(const PolicySet& set, const std::vector<int>& sp_fps, Mode mode = Mode::Argmax);
  std::string name() const override { return policy_kind_name(PolicyKind::Network); }
  void begin(int sp) override;
  PolicyDecision decide(const PolicyInput& input, std::mt19937_64& rng) override;

 private:
  std::vector<PolicyNetwork> networks_;  // in the order of sp_fps
  Mode mode_;
  int current_ = 0;
};

}  // namespace shr
