#include "result_files.h"

#include <cstdio>
#include <filesystem>

#include "progress.h"
#include "shr/common/atomic_file.h"

namespace shr::app {

namespace {

// Checked before any work: a long run must not end in a file it cannot write.
std::string in_an_existing_folder(const std::string& path) {
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  if (std::filesystem::is_directory(folder)) return "";
  return path + ": the folder " + folder.string() + " does not exist";
}

}  // namespace

void add_result_file_options(CLI::App& c, ResultFiles& files) {
  c.add_option("--csv", files.csv,
               "Write one row per sample and method (id, occlusion, s, s1-s3, NRME, NME, "
               "occluded FPs' NME, failure, pose, visibility errors, time) to this CSV file")
      ->check(in_an_existing_folder);
  c.add_option("--json", files.json,
               "Write the same rows, a summary per method and occlusion level and what made "
               "them (version, data, settings) to this JSON file")
      ->check(in_an_existing_folder);
  c.add_flag("--quiet", files.quiet, "Print nothing but errors (no tables, no progress)")
      ->each([](const std::string&) { set_progress_quiet(true); });
}

namespace {

void write_files(const ResultFiles& files, const std::vector<ResultRow>& rows, const std::string& json) {
  const auto write = [&](const std::string& path, const std::string& text) {
    if (path.empty()) return;
    write_file_atomically(path, [&](std::ostream& out) { out << text; });
    if (!files.quiet) std::printf("wrote %s (%zu rows)\n", path.c_str(), rows.size());
  };
  write(files.csv, results_csv(rows));
  write(files.json, json);
}

}  // namespace

void write_result_files(const ResultFiles& files, const std::vector<ResultRow>& rows,
                        const Metadata& metadata) {
  write_files(files, rows, files.json.empty() ? "" : results_json(rows, metadata));
}

void write_shard_files(const ResultFiles& files, const ShardResult& shard) {
  write_files(files, sample_rows(shard.samples), shard_result_json(shard));
}

}  // namespace shr::app
