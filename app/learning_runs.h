// The runs behind learning.h's interface, compiled into the torch plugin.
#pragma once

#include "learning.h"

namespace shr::app {

void run_train_detector(TrainDetectorOptions o);
void run_train_policy(TrainPolicyOptions o);
void run_choose_feature_layer(const std::vector<std::string>& entries, const std::string& fp_net);

}  // namespace shr::app
