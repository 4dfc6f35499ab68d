// The ranks of a process group as threads of one test process, on the loopback address.
#pragma once

#include <functional>
#include <thread>
#include <vector>

#include "shr/common/free_port.h"
#include "shr/learn/process_group.h"

namespace shr::test {

inline ProcessGroupSettings loopback(int rank, int size, int port, double timeout = 20) {
  ProcessGroupSettings s;
  s.rank = rank, s.world_size = size, s.master_port = port, s.timeout_seconds = timeout;
  return s;
}

// Runs `rank` once per rank of a group of `size`, each on a thread with its own group.
inline void run_ranks(int size, const std::function<void(const ProcessGroup&)>& rank) {
  const int port = free_loopback_port();
  std::vector<std::thread> threads;
  for (int r = 0; r < size; ++r)
    threads.emplace_back([&, r] {
      const ProcessGroup group(loopback(r, size, port));
      rank(group);
    });
  for (std::thread& t : threads) t.join();
}

}  // namespace shr::test
