// The output folder of a command that writes samples (synth, occlude, maps, reconstruct): the
// run's options as its dataset.json records them, and the folder taken for the run
// (output_lock.h) after checking that it holds no other run's samples.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "shr/data/output_lock.h"

namespace shr::app {

// Every option of `command` with its values as given (or its default; [] when neither), by
// its long name (or positional name), but those that cannot change what the run writes:
// --out (the folder itself), --shard (the jobs of one run), --threads, --overwrite.
nlohmann::json recorded_options(const CLI::App& command);

// Takes `dir` (FLAG's value) for this run of `command`. Refuses, naming the options that
// differ, a folder whose dataset.json records another run's options, unless `replacing` (shr
// synth --overwrite, which removes the old samples); an older dataset.json that records
// none counts as another run's when the folder holds samples.
std::unique_ptr<OutputLock> lock_output_folder(const std::string& flag, const std::string& dir,
                                               const CLI::App& command, bool replacing = false);

// After a run that wrote no sample into a folder it found missing or empty, and released its
// lock: removes its dataset.json, and the folder when that leaves it empty; nothing while the
// folder holds samples or another job's lock.
void remove_if_nothing_written(const std::string& dir);

}  // namespace shr::app
