#include "shr/registration/policy.h"

#include "shr/registration/move_alternatives.h"

namespace shr {

const char* policy_kind_name(PolicyKind kind) {
  switch (kind) {
    case PolicyKind::Network:
      return "network";
    case PolicyKind::Greedy:
      return "greedy";
    case PolicyKind::Random:
      return "random";
  }
  return "?";
}

std::optional<PolicyKind> policy_kind_from_name(std::string_view name) {
  for (PolicyKind k : kPolicyKinds) {
    if (name == policy_kind_name(k)) return k;
  }
  return std::nullopt;
}

std::vector<std::string> policy_kind_names() {
  std::vector<std::string> names;
  for (PolicyKind k : kPolicyKinds) names.emplace_back(policy_kind_name(k));
  return names;
}

const char* action_name(Action a) {
  static const char* const names[] = {"up", "down", "left", "right"};
  return names[static_cast<int>(a)];
}

Eigen::Vector2f action_offset(Action a, float step) {
  switch (a) {
    case Action::Up:
      return {0, -step};
    case Action::Down:
      return {0, step};
    case Action::Left:
      return {-step, 0};
    case Action::Right:
      return {step, 0};
  }
  return {0, 0};
}

Action best_action(const std::array<float, kNumActions>& scores) {
  Action best = Action::Up;
  for (int a = 1; a < kNumActions; ++a)
    if (scores[a] > scores[static_cast<int>(best)]) best = static_cast<Action>(a);
  return best;
}

PolicyDecision GreedyPolicy::decide(const PolicyInput& input, std::mt19937_64&) {
  std::array<float, kNumActions> scores{};
  for (int a = 0; a < kNumActions; ++a) scores[a] = input.score_after(static_cast<Action>(a));
  PolicyDecision d;
  d.action = best_action(scores);
  d.probabilities[static_cast<int>(d.action)] = 1.0f;
  return d;
}

PolicyDecision RandomPolicy::decide(const PolicyInput&, std::mt19937_64& rng) {
  PolicyDecision d;
  d.probabilities.fill(1.0f / kNumActions);
  d.action = static_cast<Action>(std::uniform_int_distribution<int>(0, kNumActions - 1)(rng));
  return d;
}

}  // namespace shr
