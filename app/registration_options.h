// What `shr register` and `shr bench` share: the engine's options and the models they load.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "shr/registration/registration_setup.h"

namespace shr::app {

// The command line's side of registration_setup.h: the settings, which policies to run and
// the weights as typed.
struct RegistrationOptions {
  RegistrationSettings settings;
  std::vector<std::string> policies{policy_kind_name(PolicyKind::Network)};  // the first: a run's
  std::string policy_mode = "argmax";
  std::string peak = peak_method_name(PeakDecoding{}.method);
  std::vector<float> lambda;

  std::vector<PolicyKind> policy_kinds() const;
  PolicyKind policy() const { return policy_kinds().front(); }
  // The settings with the weights and the policy mode as typed.
  RegistrationSettings typed_settings() const;
  // The set-up these options ask for (loads what they name; throws naming a file that does not load).
  RegistrationSetup setup() const;
};

inline void add_registration_options(CLI::App& c, RegistrationOptions& o) {
  RegistrationSettings& s = o.settings;
  c.add_option("--model", s.model, "Face model to register (default: the one each sample names)");
  c.add_flag("--generic", s.generic, "Register the mean shape even when a sample knows its own");
  c.add_option("--visibility", s.visibility,
               "Visibility model (default: the one the maps' FP-net was trained with, else "
               "assets/visibility/default.json)");
  c.add_option("--references", s.references,
               "Reference database for SP retrieval (shr build-reference; default: the one the "
               "maps' FP-net names); without one SPs start by reprojection");
  c.add_option("--policy", o.policies,
               "network (the trained policy networks), greedy (the best of the four moves by "
               "score) or random; several: one registration with each, side by side")
      ->check(CLI::IsMember(shr::policy_kind_names()))
      ->capture_default_str();
  c.add_option("--policy-file", s.policy_file,
               "Policy networks (shr train-policy's policy.json; default: "
               "assets/policy/default.json)");
  c.add_option("--policy-mode", o.policy_mode,
               "How the networks act: argmax (the most likely action) or sample (as in training)")
      ->check(CLI::IsMember({"argmax", "sample"}))
      ->capture_default_str();
  // The ranges are refinement.h's, checked once parsing is done (a usage error, exit 2).
  c.add_option("--iterations", s.params.iterations, "T2, 1 to " + std::to_string(kMaxIterations))
      ->capture_default_str();
  c.add_option("--steps", s.params.steps, "T1, 1 to " + std::to_string(kMaxSteps))
      ->capture_default_str();
  c.add_option("--step", s.params.step_fraction,
               "epsilon2: a move is this times omega (1e-4 to 0.5)")
      ->capture_default_str();
  c.add_option("--lambda", o.lambda,
               "lambda1 lambda2 lambda3, each 0 to 1 (default 0.21 0.60 0.19)")
      ->expected(3);
  c.add_option("--blur", s.params.blur, "Score blur, 0 to 20 map pixels")->capture_default_str();
  c.add_option("--peak", o.peak,
               "How an FP map becomes a point: dark (sub-pixel, DARK's Taylor step on the map "
               "modulated at --peak-sigma) or argmax (the paper's maximum)")
      ->check(CLI::IsMember({"dark", "argmax"}))
      ->capture_default_str();
  c.add_option("--peak-sigma", s.params.peak.sigma,
               "DARK's modulation, map pixels (the detector's training sigma), 0.05 to " +
                   std::to_string(static_cast<int>(kMaxPeakSigma)))
      ->capture_default_str();
  c.add_option("--sps", s.params.sp_fps,
               "FP indices of the SensiblePoints, each once (default 6 11 18)");
  c.add_option("--seed", s.params.seed, "Seed for the random policy")->capture_default_str();
  c.add_flag("--fit-shape", s.params.fit_shape,
             "Beyond the paper: fit the model's identity to the visible FPs and "
             "the SPs of the registered hypothesis, so that FPs judged occluded get the "
             "personalised shape's projection (needs a model with bases, e.g. BFM or ICT)");
  c.parse_complete_callback([&o] {
    try {
      validate(o.typed_settings().params);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError(e.what());
    }
  });
}

inline std::vector<PolicyKind> RegistrationOptions::policy_kinds() const {
  std::vector<PolicyKind> kinds;
  for (const std::string& name : policies) kinds.push_back(*policy_kind_from_name(name));
  return kinds;
}

inline RegistrationSettings RegistrationOptions::typed_settings() const {
  RegistrationSettings s = settings;
  if (!lambda.empty()) s.params.weights = {lambda[0], lambda[1], lambda[2]};
  s.policy_mode = policy_mode == "sample" ? NetworkPolicy::Mode::Sample : NetworkPolicy::Mode::Argmax;
  s.params.peak.method = peak_method_from_name(peak);
  return s;
}

inline RegistrationSetup RegistrationOptions::setup() const {
  return RegistrationSetup(typed_settings(), policy_kinds());
}

}  // namespace shr::app
