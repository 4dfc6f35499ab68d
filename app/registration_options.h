// What `shr register` and `shr bench` share: the engine's options and the models they load.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "shr/model/face_model_io.h"
#include "shr/registration/policy_network.h"
#include "shr/registration/refinement.h"

namespace shr::app {

struct RegistrationOptions {
  std::string model;  // empty: the model each sample names
  std::string visibility, references;
  bool generic = false;
  std::vector<std::string> policies{"network"};  // the first is the one a run uses
  std::string policy_file;                      // empty: assets/policy/default.json
  std::string policy_mode = "argmax";
  RefinementParams params;
  std::vector<float> lambda;
};

inline void add_registration_options(CLI::App& c, RegistrationOptions& o) {
  c.add_option("--model", o.model, "Face model to register (default: the one each sample names)");
  c.add_flag("--generic", o.generic, "Register the mean shape even when a sample knows its own");
  c.add_option("--visibility", o.visibility,
               "Visibility model (default: the one the maps' FP-net was trained with, else "
               "assets/visibility/default.json)");
  c.add_option("--references", o.references,
               "Reference database for SP retrieval (shr build-reference; default: the one the "
               "maps' FP-net names); without one SPs start by reprojection");
  c.add_option("--policy", o.policies,
               "network (the trained policy networks), greedy (the best of the four moves by "
               "score) or random; several: one registration with each, side by side")
      ->check(CLI::IsMember(shr::policy_kind_names()))
      ->capture_default_str();
  c.add_option("--policy-file", o.policy_file,
               "Policy networks (shr train-policy's policy.json; default: "
               "assets/policy/default.json)");
  c.add_option("--policy-mode", o.policy_mode,
               "How the networks act: argmax (the most likely action) or sample (as in training)")
      ->check(CLI::IsMember({"argmax", "sample"}))
      ->capture_default_str();
  c.add_option("--iterations", o.params.iterations, "T2")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  c.add_option("--steps", o.params.steps, "T1")->check(CLI::Range(1, 1000))->capture_default_str();
  c.add_option("--step", o.params.step_fraction, "epsilon2: a move is this times omega")
      ->check(CLI::Range(1e-4f, 0.5f))
      ->capture_default_str();
  c.add_option("--lambda", o.lambda, "lambda1 lambda2 lambda3 (default 0.21 0.60 0.19)")
      ->expected(3);
  c.add_option("--blur", o.params.blur, "Score blur, map pixels")
      ->check(CLI::Range(0.0f, 20.0f))
      ->capture_default_str();
  c.add_option("--sps", o.params.sp_fps, "FP indices of the SensiblePoints (default 6 11 18)")
      ->check(CLI::Range(0, 18));
  c.add_option("--seed", o.params.seed, "Seed for the random policy")->capture_default_str();
}

// The models a run loads once: face models by reference, the visibility model, references.
class RegistrationContext {
 public:
  explicit RegistrationContext(RegistrationOptions options);
  // The model to register for a sample: its personalised shape when known (unless --generic).
  // Thread-safe: face models are loaded once each, whichever thread asks first.
  RegistrationModel model_for(const Sample& sample);
  // The visibility model and references are the options', else the ones the sample's maps
  // were made with (maps_visibility_model, maps_reference_database), else the shipped
  // visibility model and none.
  RegistrationInput input_for(const Sample& sample, const RegistrationModel& model) const {
    const auto own = options_.visibility.empty() ? maps_visibility_model(sample) : nullptr;
    const auto refs = references_ ? nullptr : maps_reference_database(sample);
    return {sample, model, own ? *own : visibility_,
            references_ ? &*references_ : refs.get()};
  }
  // A fresh policy of the given name (default: the first of --policy).
  std::unique_ptr<Policy> make_policy(const std::string& name = {}) const;
  const RegistrationOptions& options() const { return options_; }

 private:
  RegistrationOptions options_;
  VisibilityModel visibility_;
  std::optional<ReferenceDatabase> references_;
  std::optional<PolicySet> networks_;
  std::map<std::string, std::shared_ptr<FaceModel>> models_;
  std::mutex models_mutex_;
};

inline RegistrationContext::RegistrationContext(RegistrationOptions o) : options_(std::move(o)) {
  if (!options_.lambda.empty()) {
    options_.params.weights = {options_.lambda[0], options_.lambda[1], options_.lambda[2]};
  }
  visibility_ = options_.visibility.empty() ? default_visibility_model()
                                            : load_visibility_model(options_.visibility);
  if (!options_.references.empty()) references_ = load_reference_database(options_.references);
  const auto& p = options_.policies;
  if (std::find(p.begin(), p.end(), "network") != p.end()) {
    networks_ = load_policy_set(options_.policy_file.empty() ? default_policy_path()
                                                             : options_.policy_file);
    NetworkPolicy(*networks_, options_.params.sp_fps);  // fails here if an SP has no network
  }
}

inline RegistrationModel RegistrationContext::model_for(const Sample& s) {
  const std::string ref = !options_.model.empty()
                              ? options_.model
                              : (s.truth && !s.truth->model.empty() ? s.truth->model : "default");
  std::shared_ptr<FaceModel> m;
  {
    const std::lock_guard<std::mutex> lock(models_mutex_);
    auto& cached = models_[ref];
    if (!cached) cached = std::make_shared<FaceModel>(load_face_model(ref));
    m = cached;
  }
  const bool own = !options_.generic && options_.model.empty() && s.truth;
  return RegistrationModel(*m, own ? m->shape(s.truth->identity, s.truth->expression) : m->mean);
}

inline std::unique_ptr<Policy> RegistrationContext::make_policy(const std::string& name) const {
  const std::string& which = name.empty() ? options_.policies.front() : name;
  if (which == "random") return std::make_unique<RandomPolicy>();
  if (which == "network") {
    if (!networks_) throw std::logic_error("no policy networks loaded");
    return std::make_unique<NetworkPolicy>(*networks_, options_.params.sp_fps,
                                           options_.policy_mode == "sample"
                                               ? NetworkPolicy::Mode::Sample
                                               : NetworkPolicy::Mode::Argmax);
  }
  return std::make_unique<GreedyPolicy>();
}

}  // namespace shr::app
