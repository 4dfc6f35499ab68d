// Reading datasets with a progress bar, for the commands that learn from one.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "progress.h"
#include "shr/data/sample_io.h"

namespace shr::app {

// Each of `entries` read by `read`, with a progress bar named `what`.
inline std::vector<Sample> read_all(const std::vector<std::string>& entries, const char* what,
                                    const std::function<Sample(const std::string&)>& read) {
  Progress progress(what, static_cast<int>(entries.size()));
  std::vector<Sample> out;
  for (const std::string& e : entries) {
    out.push_back(read(e));
    progress.advance();
  }
  progress.finish();
  return out;
}

inline std::vector<Sample> load_dataset(const std::string& dir) {
  return read_all(list_dataset(dir), "read", [](const std::string& e) { return read_dataset_entry(e); });
}

}  // namespace shr::app
