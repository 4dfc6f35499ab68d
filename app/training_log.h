// train-policy's training.csv: one row per epoch, the whole file rewritten atomically after
// each epoch (atomic_file.h) instead of appended to, so a run killed mid-write leaves the
// previous complete log, never a torn last line that breaks `shr report --training`. On
// --resume it keeps the rows of the epochs the checkpoint holds (a row past the checkpoint is
// an epoch the run repeats; a row that does not parse is dropped).
#pragma once

#include <string>
#include <vector>

namespace shr::app {

class TrainingLog {
 public:
  // Starts a new log at `path`, or with `resume` continues the one there after `epochs_done`.
  TrainingLog(std::string path, int epochs_done, bool resume);
  // Adds the row of `epoch` (its fields after the epoch, comma-separated) and rewrites the file.
  void add(int epoch, const std::string& fields);

 private:
  std::string path_;
  std::vector<std::string> rows_;
};

}  // namespace shr::app
