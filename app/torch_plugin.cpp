// The torch plugin's entry points (libshr_torch.so): the torch runtime that runs the
// networks (torch_runtime.h), and the commands that train (learning.h). The plugin holds its
// own copy of the static libraries it uses; the process state those keep (the command line
// a run records) is handed over here.
#include "command_line.h"
#include "learning_runs.h"
#include "shr/learn/libtorch_runtime.h"

namespace shr::app {
namespace {

class TorchLearning final : public Learning {
 public:
  void train_detector(const TrainDetectorOptions& o) const override { run_train_detector(o); }
  void train_policy(const TrainPolicyOptions& o) const override { run_train_policy(o); }
  void choose_feature_layer(const std::vector<std::string>& entries, const std::string& fp_net) const override {
    run_choose_feature_layer(entries, fp_net);
  }
};

}  // namespace
}  // namespace shr::app

extern "C" __attribute__((visibility("default"))) const shr::TorchRuntime* shr_torch_runtime() {
  return &shr::libtorch_runtime();
}

extern "C" __attribute__((visibility("default"))) const shr::app::Learning* shr_learning(const char* command_line) {
  shr::app::set_command_line(command_line);
  static const shr::app::TorchLearning learning;
  return &learning;
}
