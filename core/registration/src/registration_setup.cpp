#include "shr/registration/registration_setup.h"

#include <algorithm>
#include <stdexcept>

#include "shr/common/load_once.h"
#include "shr/model/face_model_io.h"

namespace shr {

RegistrationSetup::RegistrationSetup(RegistrationSettings settings,
                                     const std::vector<PolicyKind>& policies)
    : settings_(std::move(settings)) {
  if (!settings_.visibility.empty()) {
    visibility_ = load_visibility_model(settings_.visibility);
  } else {
    try {
      visibility_ = default_visibility_model();
    } catch (const std::exception& e) {
      visibility_error_ = std::string("the shipped visibility model did not load: ") + e.what();
    }
  }
  if (!settings_.references.empty()) references_ = load_reference_database(settings_.references);
  if (std::find(policies.begin(), policies.end(), PolicyKind::Network) == policies.end()) return;
  if (!settings_.policy_file.empty()) {
    networks_ = load_policy_set(settings_.policy_file);
  } else {
    try {
      networks_ = load_policy_set(default_policy_path());
    } catch (const std::exception& e) {
      networks_error_ = std::string("the shipped policy networks did not load: ") + e.what();
    }
  }
  if (networks_) NetworkPolicy(*networks_, settings_.params.sp_fps);  // throws: an SP has no network
}

namespace {

std::string own_model_reference(const Sample& s) {
  return s.truth && !s.truth->model.empty() ? s.truth->model : "default";
}

// Each model once for the process, whichever set-up asks.
std::shared_ptr<const FaceModel> load_model(const std::string& ref) {
  return load_once<FaceModel>(ref, [](const std::string& r) { return load_face_model(r); });
}

}  // namespace

std::string RegistrationSetup::model_reference(const Sample& s) const {
  return settings_.model.empty() ? own_model_reference(s) : settings_.model;
}

std::shared_ptr<const FaceModel> RegistrationSetup::face_model(const Sample& s) const {
  return load_model(model_reference(s));
}

std::shared_ptr<const FaceModel> RegistrationSetup::truth_model(const Sample& s) const {
  return load_model(own_model_reference(s));
}


RegistrationModel RegistrationSetup::model_for(const Sample& s) const {
  return model_for(s, *face_model(s));
}

RegistrationModel RegistrationSetup::model_for(const Sample& s, const FaceModel& m) const {
  const bool own = !settings_.generic && settings_.model.empty() && s.truth;
  return RegistrationModel(m, own ? true_shape(s, m) : m.mean);
}

Eigen::Matrix3Xf true_shape(const Sample& s, const FaceModel& m) {
  if (!s.truth) return m.mean;
  try {
    return m.shape(s.truth->identity, s.truth->expression);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("sample '" + s.id + "': field 'truth.identity' or 'truth.expression' does not fit " +
                             m.name + " (" + e.what() + ")");
  }
}

const VisibilityModel& RegistrationSetup::visibility_for(const Sample& s) const {
  if (settings_.visibility.empty()) {
    if (const auto own = maps_visibility_model(s)) return *own;  // kept for the process
  }
  if (!visibility_) throw std::runtime_error(visibility_error_);
  return *visibility_;
}

const ReferenceDatabase* RegistrationSetup::references_for(const Sample& s) const {
  if (references_) return &*references_;
  return maps_reference_database(s).get();  // kept for the process
}

RegistrationInput RegistrationSetup::input_for(const Sample& s, const RegistrationModel& m) const {
  return {s, m, visibility_for(s), references_for(s)};
}

const PolicySet& RegistrationSetup::networks_for(const Sample* s) const {
  if (settings_.policy_file.empty() && s) {
    if (const auto own = maps_policy_set(*s)) return *own;  // kept for the process
  }
  if (!networks_) {
    throw std::runtime_error(networks_error_.empty() ? "no policy networks were loaded"
                                                     : networks_error_);
  }
  return *networks_;
}

std::unique_ptr<Policy> RegistrationSetup::make_policy(PolicyKind kind, const Sample* s) const {
  switch (kind) {
    case PolicyKind::Network:
      return std::make_unique<NetworkPolicy>(networks_for(s), settings_.params.sp_fps,
                                             settings_.policy_mode);
    case PolicyKind::Greedy:
      return std::make_unique<GreedyPolicy>();
    case PolicyKind::Random:
      return std::make_unique<RandomPolicy>();
  }
  throw std::logic_error("unknown policy kind");
}

std::string RegistrationSetup::problems() const {
  std::string out = visibility_error_;
  if (!networks_error_.empty()) out += (out.empty() ? "" : "; ") + networks_error_;
  return out;
}

Trace RegistrationSetup::register_sample(const Sample& s, const RegistrationModel& m,
                                         PolicyKind kind) const {
  return refine(input_for(s, m), *make_policy(kind, &s), settings_.params);
}

}  // namespace shr
