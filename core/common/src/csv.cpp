#include "shr/common/csv.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "shr/common/input_file.h"
#include "shr/common/limits.h"

namespace shr {

std::string csv_quoted(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_number(const std::optional<float>& value) {
  if (!value) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", *value);
  return text;
}

std::optional<std::vector<std::string>> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool in_quotes = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  if (in_quotes) return std::nullopt;
  return fields;
}

int CsvTable::column(const std::string& name) const {
  const auto at = std::find(header.begin(), header.end(), name);
  return at == header.end() ? -1 : static_cast<int>(at - header.begin());
}

std::vector<CsvRecord> csv_records(const std::string& text) {
  std::istringstream in(text);
  std::vector<CsvRecord> records;
  std::string line;
  for (int number = 1, next = 1; std::getline(in, line); number = ++next) {
    if (line.empty() || line == "\r") continue;
    auto fields = csv_fields(line);
    // A quoted field may hold line breaks (RFC 4180, as Python's csv writes a note): the
    // record goes on over the next lines until its quote closes.
    for (std::string more; !fields && std::getline(in, more); ++next) {
      line += "\n" + more;
      fields = csv_fields(line);
    }
    records.push_back({number, std::move(fields)});
  }
  return records;
}

CsvTable parse_csv(const std::string& text, const std::string& what) {
  CsvTable table;
  for (const CsvRecord& record : csv_records(text)) {
    const std::string where = what + ", line " + std::to_string(record.line);
    if (!record.fields) throw std::runtime_error(where + ": a quote is left open");
    const std::vector<std::string>& fields = *record.fields;
    if (table.header.empty()) {
      table.header = fields;
    } else if (fields.size() != table.header.size()) {
      throw std::runtime_error(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                               std::to_string(table.header.size()));
    } else {
      table.rows.push_back(fields);
    }
  }
  if (table.header.empty()) throw std::runtime_error(what + ": no CSV header (the file is empty)");
  return table;
}

CsvTable read_csv_file(const std::string& path) {
  const std::optional<std::string> text = read_input_file(path, limits::kMaxCsvFileBytes, "a CSV file");
  if (!text) throw std::runtime_error(path + ": cannot read the file");
  return parse_csv(*text, path);
}

}  // namespace shr
