// A batch command's bad entries: each is named on one line as it is met and the batch goes on
// with the others; at the end the command says how many there were and exits 1. What
// `shr register`, `maps`, `dataset validate` and `list` do, for every command over a dataset.
#pragma once

#include <cstdio>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>

namespace shr::app {

// "ENTRY: WHY", or WHY alone when it names the entry already.
inline std::string entry_error(const std::string& entry, const std::string& why) {
  return why.find(entry) == std::string::npos ? entry + ": " + why : why;
}

class BatchErrors {
 public:
  // Runs `work` on `entry`; when it throws, prints "error: ENTRY: WHY" (the message alone when
  // it names the entry already) and counts the entry. Safe from several threads.
  bool attempt(const std::string& entry, const std::function<void()>& work) {
    try {
      work();
      return true;
    } catch (const std::exception& e) {
      const std::lock_guard<std::mutex> lock(mutex_);
      std::fflush(stdout);
      std::fprintf(stderr, "error: %s\n", entry_error(entry, e.what()).c_str());
      ++count_;
      return false;
    }
  }

  int count() const { return count_; }

  // Throws "N of TOTAL WHAT failed (see above)" when any entry did: call it after the batch has
  // written what the good entries gave.
  void check(size_t total, const std::string& what) const {
    if (count_)
      throw std::runtime_error(std::to_string(count_) + " of " + std::to_string(total) + " " + what +
                               " failed (see above)");
  }

 private:
  std::mutex mutex_;
  int count_ = 0;
};

}  // namespace shr::app
