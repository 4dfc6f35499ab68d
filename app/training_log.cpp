#include "training_log.h"

#include <filesystem>
#include <sstream>

#include "shr/common/atomic_file.h"
#include "shr/common/csv.h"
#include "shr/common/input_file.h"
#include "shr/common/limits.h"

namespace shr::app {

namespace {

constexpr char kHeader[] =
    "epoch,seconds,train_reward,train_gain,train_best,validation_reward,validation_gain,"
    "validation_best";
constexpr size_t kColumns = 8;

std::string file_text(const std::string& path) {
  std::optional<std::string> text = read_input_file(path, limits::kMaxCsvFileBytes, "a CSV file");
  return text ? std::move(*text) : std::string();
}

// The rows of an earlier log that the checkpoint covers: whole rows of epochs 1..epochs_done.
std::vector<std::string> kept_rows(const std::string& path, int epochs_done) {
  std::vector<std::string> rows;
  const std::vector<CsvRecord> records = csv_records(file_text(path));
  for (size_t i = 1; i < records.size(); ++i) {
    const auto& fields = records[i].fields;
    if (!fields || fields->size() != kColumns) continue;
    int epoch = 0;
    if (!(std::istringstream((*fields)[0]) >> epoch) || epoch < 1 || epoch > epochs_done) continue;
    std::string row;
    for (const std::string& f : *fields) row += (row.empty() ? "" : ",") + f;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TrainingLog::TrainingLog(std::string path, int epochs_done, bool resume) : path_(std::move(path)) {
  if (resume && std::filesystem::exists(path_)) rows_ = kept_rows(path_, epochs_done);
}

void TrainingLog::add(int epoch, const std::string& fields) {
  rows_.push_back(std::to_string(epoch) + "," + fields);
  write_file_atomically(path_, [&](std::ostream& out) {
    out << kHeader << '\n';
    for (const std::string& r : rows_) out << r << '\n';
  });
}

}  // namespace shr::app
