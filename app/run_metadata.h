// What a run's results record of how they were made: the command, the data, the settings
// and seeds of the registration, so that a figure can be made again.
#pragma once

#include <string>
#include <vector>

#include "registration_options.h"
#include "shr/evaluation/results.h"

namespace shr::app {

Metadata run_metadata(const RegistrationOptions& options, const std::vector<std::string>& inputs);

}  // namespace shr::app
