// Running independent work items on a few threads (the machines have 2 cores).
#pragma once

#include <functional>

namespace shr {

// Calls work(i) for i in [0, count) on up to `threads` threads, each item exactly once. The
// first exception thrown stops the handing out of further items and is rethrown here once
// every thread has finished.
void parallel_for(int count, int threads, const std::function<void(int)>& work);

}  // namespace shr
