// Reading datasets with a progress bar, for the commands that learn from one.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "batch_errors.h"
#include "progress.h"
#include "shr/data/sample_io.h"

namespace shr::app {

// Each of `entries` read by `read`, with a progress bar named `what`; an entry that does not
// read is named, counted in `errors` and left out.
inline std::vector<Sample> read_all(const std::vector<std::string>& entries, const char* what,
                                    const std::function<Sample(const std::string&)>& read,
                                    BatchErrors& errors) {
  Progress progress(what, static_cast<int>(entries.size()));
  std::vector<Sample> out;
  for (const std::string& e : entries) {
    errors.attempt(e, [&] { out.push_back(read(e)); });
    progress.advance();
  }
  progress.finish();
  return out;
}

inline std::vector<Sample> load_dataset(const std::string& dir, BatchErrors& errors) {
  return read_all(list_dataset(dir), "read", [](const std::string& e) { return read_dataset_entry(e); },
                  errors);
}

// A whole dataset for a command that needs all of it (training): every bad entry named, then
// std::runtime_error when there was one.
inline std::vector<Sample> load_whole_dataset(const std::string& dir) {
  BatchErrors errors;
  std::vector<Sample> samples = load_dataset(dir, errors);
  errors.check(samples.size() + static_cast<size_t>(errors.count()), "samples of " + dir);
  return samples;
}

}  // namespace shr::app
