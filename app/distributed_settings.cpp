// distributed_options.h's resolution, in the torch plugin.
#include <cstdio>
#include <stdexcept>

#include "distributed_options.h"
#include "progress.h"

namespace shr::app {

ProcessGroupSettings process_group_settings(const DistributedOptions& o) {
  ProcessGroupSettings s = process_group_from_environment();
  if (o.world_size > 0) s.world_size = o.world_size;
  if (o.rank >= 0) s.rank = o.rank;
  if (!o.master.empty()) {
    const size_t colon = o.master.rfind(':');
    if (colon == std::string::npos || colon == 0)
      throw std::invalid_argument("--master " + o.master + ": not ADDR:PORT");
    s.master_addr = o.master.substr(0, colon);
    try {
      size_t used = 0;
      s.master_port = std::stoi(o.master.substr(colon + 1), &used);
      if (used != o.master.size() - colon - 1) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw std::invalid_argument("--master " + o.master + ": the port is not a number");
    }
  }
  if (o.timeout > 0) s.timeout_seconds = o.timeout;
  validate(s);
  return s;
}

void quiet_unless_rank_0(const ProcessGroup& group) {
  if (group.writes()) return;
  set_progress_quiet(true);
  if (!std::freopen("/dev/null", "w", stdout))
    throw std::runtime_error(group.describe() + ": cannot silence its output (/dev/null)");
}

}  // namespace shr::app
