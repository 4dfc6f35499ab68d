#include "result_files.h"

#include <cstdio>

#include "progress.h"
#include "shr/common/atomic_file.h"

namespace shr::app {

void add_result_file_options(CLI::App& c, ResultFiles& files) {
  c.add_option("--csv", files.csv,
               "Write one row per sample and method (id, occlusion, s, s1-s3, NRME, NME, "
               "occluded FPs' NME, failure, pose, visibility errors, time) to this CSV file");
  c.add_option("--json", files.json,
               "Write the same rows, a summary per method and occlusion level and what made "
               "them (version, data, settings) to this JSON file");
  c.add_flag("--quiet", files.quiet, "Print nothing but errors (no tables, no progress)")
      ->each([](const std::string&) { set_progress_quiet(true); });
}

void write_result_files(const ResultFiles& files, const std::vector<ResultRow>& rows,
                        const Metadata& metadata) {
  const auto write = [&](const std::string& path, const std::string& text) {
    if (path.empty()) return;
    write_file_atomically(path, [&](std::ostream& out) { out << text; });
    if (!files.quiet) std::printf("wrote %s (%zu rows)\n", path.c_str(), rows.size());
  };
  write(files.csv, results_csv(rows));
  write(files.json, results_json(rows, metadata));
}

}  // namespace shr::app
