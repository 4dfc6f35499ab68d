#include "run_metadata.h"

#include <sstream>

#include "command_line.h"
#include "shr/common/version.h"

namespace shr::app {

namespace {

template <class T>
std::string joined(const std::vector<T>& values) {
  std::ostringstream text;
  for (size_t i = 0; i < values.size(); ++i) text << (i ? " " : "") << values[i];
  return text.str();
}

template <class T>
std::string text(const T& value) {
  return joined(std::vector<T>{value});
}

std::string or_default(const std::string& value, const std::string& fallback) {
  return value.empty() ? fallback : value;
}

}  // namespace

Metadata run_metadata(const RegistrationOptions& o, const std::vector<std::string>& inputs) {
  const RegistrationSettings& s = o.settings;
  const RefinementParams& p = s.params;
  const ScoreWeights w = o.lambda.empty() ? p.weights : ScoreWeights{o.lambda[0], o.lambda[1], o.lambda[2]};
  return {{"tool", std::string(kToolName) + " " + shr_version()},
          {"commit", shr_commit()},
          {"command", command_line()},
          {"data", joined(inputs)},
          {"model", or_default(s.model, "each sample's own")},
          {"shape", s.generic ? "the mean shape" : "each sample's own where it knows one"},
          {"visibility", or_default(s.visibility, "the maps' detector's, else the shipped one")},
          {"references", or_default(s.references, "the maps' detector's, else none")},
          {"policies", joined(o.policies)},
          {"policy_file", or_default(s.policy_file, "the maps' detector's, else the shipped networks")},
          {"policy_mode", o.policy_mode},
          {"lambda", joined(std::vector<float>{w.lambda1, w.lambda2, w.lambda3})},
          {"T1", text(p.steps)},
          {"T2", text(p.iterations)},
          {"epsilon2", text(p.step_fraction)},
          {"blur", text(p.blur)},
          {"peak", std::string(peak_method_name(p.peak.method)) + " (sigma " + text(p.peak.sigma) + ")"},
          {"sps", joined(p.sp_fps)},
          {"seed", text(p.seed)},
          {"fit_shape", p.fit_shape ? "yes" : "no"}};
}

}  // namespace shr::app
