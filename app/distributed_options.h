// The options that make a training command one rank of a data-parallel run
// (process_group.h): each overrides the environment torchrun or srun sets.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "shr/learn/process_group.h"

namespace shr::app {

struct DistributedOptions {  // unset: from the environment
  int rank = -1, world_size = 0;
  std::string master;  // ADDR:PORT
  double timeout = 0;
};

// --rank, --world-size, --master, --dist-timeout (in shr: distributed_options.cpp).
void add_distributed_options(CLI::App& command, DistributedOptions& o);

// The environment's settings with the options over them; throws std::invalid_argument naming
// what is out of range (in the torch plugin, which has process_group.h's code:
// distributed_settings.cpp).
ProcessGroupSettings process_group_settings(const DistributedOptions& o);

// Rank 0 speaks for the run: the others print nothing to stdout and show no progress (their
// errors still reach stderr). In the torch plugin too.
void quiet_unless_rank_0(const ProcessGroup& group);

}  // namespace shr::app
