#include "shr/data/review_flags.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "shr/common/csv.h"
#include "shr/common/input_file.h"
#include "shr/common/limits.h"

namespace shr {

std::map<std::string, Flag> parse_review_flags(const std::string& csv, const std::string& what) {
  const std::vector<CsvRecord> records = csv_records(csv);
  const auto is_header = [](const CsvRecord& r) {
    return r.fields && r.fields->size() >= 3 && (*r.fields)[0] == "id" &&
           (*r.fields)[1] == "flagged" && (*r.fields)[2] == "note";
  };
  if (records.empty() || !is_header(records[0]))
    throw std::runtime_error(what + ": not a review CSV (its header does not begin \"id,flagged,note\")");
  std::map<std::string, Flag> flags;
  for (size_t i = 1; i < records.size(); ++i) {
    const auto& fields = records[i].fields;
    if (!fields || fields->size() < 3 || ((*fields)[1] != "0" && (*fields)[1] != "1")) {
      throw std::runtime_error(what + ": line " + std::to_string(records[i].line) +
                               " is not id,flagged (0 or 1),note,...");
    }
    flags[(*fields)[0]] = {(*fields)[1] == "1", (*fields)[2]};
  }
  return flags;
}

std::map<std::string, Flag> read_review_flags(const std::string& path) {
  const std::optional<std::string> text = read_input_file(path, limits::kMaxCsvFileBytes, "a CSV file");
  if (!text) throw std::runtime_error(path + ": cannot read the review CSV");
  return parse_review_flags(*text, path);
}

}  // namespace shr
