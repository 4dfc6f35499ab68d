#include "distributed_options.h"

namespace shr::app {

void add_distributed_options(CLI::App& c, DistributedOptions& o) {
  const char* group = "Data parallel (shr launch sets these; so do torchrun and srun)";
  c.add_option("--rank", o.rank, "This process's rank (default: $RANK, else $SLURM_PROCID, else 0)")
      ->check(CLI::NonNegativeNumber)
      ->group(group);
  c.add_option("--world-size", o.world_size,
               "Processes in the run (default: $WORLD_SIZE, else $SLURM_NTASKS, else 1)")
      ->check(CLI::PositiveNumber)
      ->group(group);
  c.add_option("--master", o.master,
               "ADDR:PORT where rank 0 meets the others (default: $MASTER_ADDR:$MASTER_PORT, "
               "else 127.0.0.1:29500)")
      ->group(group);
  c.add_option("--dist-timeout", o.timeout,
               "Seconds a rank waits for the others before it stops with an error (default: "
               "$SHR_DIST_TIMEOUT, else 600)")
      ->check(CLI::PositiveNumber)
      ->group(group);
}

}  // namespace shr::app
