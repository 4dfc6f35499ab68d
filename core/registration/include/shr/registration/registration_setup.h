// What a registration is set up with, for every caller (shr register, shr bench, tune-lambda,
// the viewer and its dataset table): the face model, the visibility model, the reference
// database and the policy, chosen by one rule.
//
// The rule, for the visibility model, the reference database and the policy networks alike:
// the file the user named, else the one the sample's maps' detector names in their provenance
// (the paper's ζ are detector specific, and so are networks trained on its maps), else the
// shipped visibility model, no references and the shipped (synthetic-world) networks.
// The face model: the one the user named, else the one the sample names, else the default
// model; registered in the sample's own shape (identity, expression) when it knows one and
// neither a model was named nor the mean shape asked for.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "shr/model/face_model.h"
#include "shr/registration/policy.h"
#include "shr/registration/policy_network.h"
#include "shr/registration/refinement.h"

namespace shr {

struct RegistrationSettings {
  std::string model;         // empty: the one each sample names
  bool generic = false;      // the mean shape even when the sample knows its own
  std::string visibility;    // empty: the maps' detector's, else the shipped one
  std::string references;    // empty: the maps' detector's, else none
  std::string policy_file;   // empty: the shipped networks (default_policy_path)
  NetworkPolicy::Mode policy_mode = NetworkPolicy::Mode::Argmax;
  RefinementParams params;
};

class RegistrationSetup {
 public:
  // Loads what the settings name, and the policy networks when `policies` holds Network;
  // a named file that does not load throws std::runtime_error naming it. A shipped default
  // that does not load is no error until it is needed (problems() says why).
  explicit RegistrationSetup(RegistrationSettings settings = {},
                             const std::vector<PolicyKind>& policies = {kPolicyKinds.begin(),
                                                                        kPolicyKinds.end()});

  const RegistrationSettings& settings() const { return settings_; }

  // The face model reference for a sample, and the model (loaded once per reference for the
  // process, thread-safe; throws naming the file when it does not load).
  std::string model_reference(const Sample& sample) const;
  std::shared_ptr<const FaceModel> face_model(const Sample& sample) const;
  // The model the sample's truth is a shape of (the one it names, else the default model),
  // whatever model the user named: what its true mesh is drawn with. Loaded as face_model.
  std::shared_ptr<const FaceModel> truth_model(const Sample& sample) const;
  // The model and shape a sample is registered with (`model`: the face model to use, as
  // face_model(sample) gives or the caller already has).
  RegistrationModel model_for(const Sample& sample) const;
  RegistrationModel model_for(const Sample& sample, const FaceModel& model) const;

  // The rule above. visibility_for throws std::runtime_error when none can be had.
  const VisibilityModel& visibility_for(const Sample& sample) const;
  const ReferenceDatabase* references_for(const Sample& sample) const;
  RegistrationInput input_for(const Sample& sample, const RegistrationModel& model) const;

  bool has_networks() const { return networks_.has_value(); }
  // The policy networks, by the rule above (the maps' detector's: {"maps": {"policy": PATH}});
  // throws std::runtime_error saying why when there are none.
  const PolicySet& networks_for(const Sample* sample) const;
  // A fresh policy of that kind for `sample` (null: the named or shipped networks); Network
  // without networks throws saying why.
  std::unique_ptr<Policy> make_policy(PolicyKind kind, const Sample* sample = nullptr) const;

  // Why the shipped defaults that did not load are missing ("" when all loaded).
  std::string problems() const;

  // Registers `sample` with the policy `kind` (the settings' parameters).
  Trace register_sample(const Sample& sample, const RegistrationModel& model,
                        PolicyKind kind) const;

 private:
  RegistrationSettings settings_;
  std::optional<VisibilityModel> visibility_;
  std::optional<ReferenceDatabase> references_;
  std::optional<PolicySet> networks_;
  std::string visibility_error_, networks_error_;
};

// The sample's true shape in `model`: its truth's identity and expression coefficients on
// the model's bases. Throws std::runtime_error naming the sample, the field and the model
// when they do not fit it (a sample made with another model).
Eigen::Matrix3Xf true_shape(const Sample& sample, const FaceModel& model);

}  // namespace shr
