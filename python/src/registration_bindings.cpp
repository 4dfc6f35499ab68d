// shr.Registration and shr.register: a registration set up by registration_setup.h's rule
// (the models, visibility model, references and policy networks), from keyword settings.
// A Registration loads what it needs once; shr.register makes one for one call.
#include <pybind11/stl.h>

#include <functional>
#include <map>

#include "bindings.h"
#include "shr/common/nul_free.h"
#include "shr/registration/visibility.h"

namespace shr::python {

namespace {

using namespace pybind11::literals;

template <typename T>
T setting(py::handle value, const std::string& key) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw py::type_error("setting '" + key + "': " + py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>() +
                         " does not convert to " + py::type_id<T>());
  }
}

// A file's path: the OS would read it only up to a NUL byte.
std::string path_setting(py::handle value, const std::string& key) {
  return nul_free("setting '" + key + "'", setting<std::string>(value, key));
}

using Setter = std::function<void(RegistrationSettings&, py::handle, const std::string&)>;

// The settings by keyword: RegistrationSettings and RefinementParams, as `shr register` names them.
const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table{
      {"model", [](auto& s, py::handle v, const auto& k) { s.model = path_setting(v, k); }},
      {"generic", [](auto& s, py::handle v, const auto& k) { s.generic = setting<bool>(v, k); }},
      {"visibility", [](auto& s, py::handle v, const auto& k) { s.visibility = path_setting(v, k); }},
      {"references", [](auto& s, py::handle v, const auto& k) { s.references = path_setting(v, k); }},
      {"policy_file", [](auto& s, py::handle v, const auto& k) { s.policy_file = path_setting(v, k); }},
      {"policy_mode",
       [](auto& s, py::handle v, const auto& k) {
         const std::string mode = setting<std::string>(v, k);
         if (mode != "argmax" && mode != "sample")
           throw py::value_error("setting 'policy_mode': '" + mode + "' is neither argmax nor sample");
         s.policy_mode = mode == "sample" ? NetworkPolicy::Mode::Sample : NetworkPolicy::Mode::Argmax;
       }},
      {"iterations", [](auto& s, py::handle v, const auto& k) { s.params.iterations = setting<int>(v, k); }},
      {"steps", [](auto& s, py::handle v, const auto& k) { s.params.steps = setting<int>(v, k); }},
      {"step", [](auto& s, py::handle v, const auto& k) { s.params.step_fraction = setting<float>(v, k); }},
      {"weights",
       [](auto& s, py::handle v, const auto& k) {
         const Eigen::VectorXf w = vector_in(v, k.c_str(), 3);
         s.params.weights = {w[0], w[1], w[2]};
       }},
      {"blur", [](auto& s, py::handle v, const auto& k) { s.params.blur = setting<float>(v, k); }},
      {"peak",
       [](auto& s, py::handle v, const auto& k) {
         try {
           s.params.peak.method = peak_method_from_name(setting<std::string>(v, k));
         } catch (const std::invalid_argument& e) {
           throw py::value_error("setting '" + k + "': " + e.what());
         }
       }},
      {"peak_sigma", [](auto& s, py::handle v, const auto& k) { s.params.peak.sigma = setting<float>(v, k); }},
      {"sps", [](auto& s, py::handle v, const auto& k) { s.params.sp_fps = setting<std::vector<int>>(v, k); }},
      {"seed", [](auto& s, py::handle v, const auto& k) { s.params.seed = setting<uint64_t>(v, k); }},
      {"fit_shape", [](auto& s, py::handle v, const auto& k) { s.params.fit_shape = setting<bool>(v, k); }},
  };
  return table;
}

std::string setting_names() {
  std::string names;
  for (const auto& [name, set] : setters()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

PolicyKind policy_kind(const std::string& name) {
  if (const auto kind = policy_kind_from_name(name)) return *kind;
  std::string known;
  for (const std::string& n : policy_kind_names()) known += (known.empty() ? "" : ", ") + n;
  throw py::value_error("policy: '" + name + "' is none of " + known);
}

Trace register_with(const RegistrationSetup& setup, const PySample& s, PolicyKind kind) {
  // The sample and the set-up are read only: other Python threads may run meanwhile.
  py::gil_scoped_release release;
  return setup.register_sample(s.sample, setup.model_for(s.sample), kind);
}

py::dict visibility_of(const RegistrationSetup& setup, const PySample& s) {
  const VisibilityResult v = infer_visibility(setup.visibility_for(s.sample), fp_maps_of(s));
  std::array<float, kNumFPs> f1{}, f2{};
  for (int k = 0; k < kNumFPs; ++k) f1[k] = v.features[k].f1, f2[k] = v.features[k].f2;
  return py::dict("visible"_a = bools_out(v.visible), "occlusion_ratio"_a = floats_out(v.occlusion_ratio),
                  "f1"_a = floats_out(f1), "f2"_a = floats_out(f2));
}

}  // namespace

RegistrationSettings settings_from(const py::kwargs& settings) {
  RegistrationSettings s;
  for (const auto& [key, value] : settings) {
    const std::string name = key.cast<std::string>();
    const auto setter = setters().find(name);
    if (setter == setters().end())
      throw py::type_error("unknown setting '" + name + "'; the settings are " + setting_names());
    setter->second(s, value, name);
  }
  validate(s.params);  // the command line's ranges (refinement.h)
  return s;
}

void bind_registration(py::module_& m) {
  py::class_<RegistrationSetup>(m, "Registration",
                                "A registration set up once (models, visibility, references, policies)")
      .def(py::init([](const py::kwargs& settings) { return RegistrationSetup(settings_from(settings)); }))
      .def(
          "register",
          [](const RegistrationSetup& setup, const PySample& s, const std::string& policy) {
            return register_with(setup, s, policy_kind(policy));
          },
          "sample"_a, "policy"_a = "network", "Registers the sample (the GIL is released meanwhile)")
      .def("visibility", &visibility_of, "sample"_a,
           "The visibility decisions for the sample's FP maps: visible, occlusion_ratio, f1, f2")
      .def_property_readonly("problems", &RegistrationSetup::problems,
                             "why shipped defaults did not load ('' when all did)");
  m.def(
      "register",
      [](const PySample& s, const std::string& policy, const py::kwargs& settings) {
        const PolicyKind kind = policy_kind(policy);
        return register_with(RegistrationSetup(settings_from(settings), {kind}), s, kind);
      },
      "sample"_a, "policy"_a = "network",
      "Registers the sample with SHR; settings: model, generic, visibility, references, policy_file, "
      "policy_mode, iterations, steps, step, weights, blur, peak, peak_sigma, sps, seed, fit_shape");
  m.def(
      "visibility",
      [](const PySample& s, const py::kwargs& settings) {
        return visibility_of(RegistrationSetup(settings_from(settings), {}), s);
      },
      "sample"_a);
  m.def(
      "detected_fps",
      [](const PySample& s) {
        return points_out(detected_fps(fp_maps_of(s)));
      },
      "sample"_a, "FP-net's prediction of each FP: the maximum of its map, 19 x 2");
}

}  // namespace shr::python
