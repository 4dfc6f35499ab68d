// Reading a whole dataset with a progress bar, for the commands that learn from one.
#pragma once

#include <string>
#include <vector>

#include "progress.h"
#include "shr/data/sample_io.h"

namespace shr::app {

inline std::vector<Sample> load_dataset(const std::string& dir) {
  const std::vector<std::string> entries = list_dataset(dir);
  Progress progress("read", static_cast<int>(entries.size()));
  std::vector<Sample> samples;
  samples.reserve(entries.size());
  for (const std::string& e : entries) {
    samples.push_back(read_dataset_entry(e));
    progress.advance();
  }
  progress.finish();
  return samples;
}

}  // namespace shr::app
