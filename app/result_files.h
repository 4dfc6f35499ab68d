// `--csv FILE`, `--json FILE` and `--quiet` of the commands that produce registration results
// (register, bench): the rows written as results.h's CSV and JSON, and nothing but errors on
// the terminal when asked.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "shr/evaluation/results.h"
#include "shr/evaluation/shard_result.h"

namespace shr::app {

struct ResultFiles {
  std::string csv, json;
  bool quiet = false;
};

void add_result_file_options(CLI::App& c, ResultFiles& files);

// Writes the files asked for (each atomically: a run stopped half-way leaves the previous
// file whole) and says so unless quiet. Throws std::runtime_error naming a file that cannot
// be written.
void write_result_files(const ResultFiles& files, const std::vector<ResultRow>& rows,
                        const Metadata& metadata);

// The same for one shard of a dataset run: its rows as the CSV, its shard result
// (shard_result.h) as the JSON.
void write_shard_files(const ResultFiles& files, const ShardResult& shard);

}  // namespace shr::app
