// Policies that move a SensiblePoint (Section 3.4): from the state τ to probabilities over
// the four actions, and the action taken. A recurrent policy network plugs in here: begin()
// starts a run of T1 moves of one SP (reset the LSTM state), decide() is one step.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace shr {

enum class Action { Up = 0, Down = 1, Left = 2, Right = 3 };
inline constexpr int kNumActions = 4;
const char* action_name(Action a);

// The image-space displacement of an action: `step` pixels (ε2 · ω); up is -y.
Eigen::Vector2f action_offset(Action a, float step);

struct PolicyInput {
  const Eigen::VectorXf& state;                     // τ, 544 values
  const std::function<float(Action)>& score_after;  // s after taking the action (for greedy)
};

struct PolicyDecision {
  std::array<float, kNumActions> probabilities{};
  Action action = Action::Up;
};

// The policies a registration can use, by the names the command line and sessions take:
// "network" (the trained policy networks), "greedy", "random".
enum class PolicyKind { Network, Greedy, Random };
inline constexpr std::array<PolicyKind, 3> kPolicyKinds{PolicyKind::Network, PolicyKind::Greedy,
                                                        PolicyKind::Random};
const char* policy_kind_name(PolicyKind kind);
std::optional<PolicyKind> policy_kind_from_name(std::string_view name);
std::vector<std::string> policy_kind_names();  // in kPolicyKinds' order

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  // A run of one SP's moves starts (which SP, 0-based).
  virtual void begin(int sp) { (void)sp; }
  virtual PolicyDecision decide(const PolicyInput& input, std::mt19937_64& rng) = 0;
};

// Tries the four actions and takes the one with the highest score (first on ties).
class GreedyPolicy : public Policy {
 public:
  std::string name() const override { return policy_kind_name(PolicyKind::Greedy); }
  PolicyDecision decide(const PolicyInput& input, std::mt19937_64& rng) override;
};

// Uniform over the four actions.
class RandomPolicy : public Policy {
 public:
  std::string name() const override { return policy_kind_name(PolicyKind::Random); }
  PolicyDecision decide(const PolicyInput& input, std::mt19937_64& rng) override;
};

}  // namespace shr
