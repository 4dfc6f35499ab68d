// The commands that train in libtorch (train-detector, train-policy, build-reference
// --choose-layer) run in the torch plugin (libshr_torch.so, torch_runtime.h): `shr` parses
// their options and loads the plugin only when one of them runs, so that its other commands
// start without libtorch.
#pragma once

#include <string>
#include <vector>

#include "distributed_options.h"
#include "registration_options.h"
#include "shr/learn/detector_training.h"
#include "shr/learn/policy_training.h"

namespace shr::app {

struct TrainDetectorOptions {
  std::string net = "fp", out;
  std::vector<std::string> data, validation;
  float validation_fraction = 0.15f;
  int limit = 0;
  bool resume = false;
  DetectorTrainingSettings settings;
  DistributedOptions distributed;
};

struct TrainPolicyOptions {
  RegistrationOptions registration;
  std::vector<std::string> data;
  int synthetic = 0, validation_count = 0;
  std::string validation;
  std::string synth_model = "default";
  std::vector<float> occlusion{0.0f, 0.01f, 0.04f, 0.09f, 0.16f, 0.25f};
  uint64_t synth_seed = 1;
  int epochs = 3;
  std::string out, init;
  bool resume = false;
  std::string reward = "paper", baseline = "previous";
  ReinforceParams reinforce;
  DistributedOptions distributed;
};

class Learning {
 public:
  virtual ~Learning() = default;
  virtual void train_detector(const TrainDetectorOptions& o) const = 0;
  virtual void train_policy(const TrainPolicyOptions& o) const = 0;
  // FP-net's retrieval layer chosen by LDA over the faces of `entries` (saved into `fp_net`).
  virtual void choose_feature_layer(const std::vector<std::string>& entries, const std::string& fp_net) const = 0;
};

// The plugin's commands (its entry point shr_learning), loading the plugin on first use; they
// record this process's command line in what they write. Throws as torch_plugin_symbol does.
const Learning& learning();

}  // namespace shr::app
