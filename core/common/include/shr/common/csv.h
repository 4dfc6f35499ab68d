// Comma-separated values as RFC 4180 quotes them: what the tool's tables are written as and
// read back from (the dataset review, registration results, training logs).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace shr {

// The text as one CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_quoted(const std::string& text);

// A number as the tool's tables write it: six significant digits ("" for none).
std::string csv_number(const std::optional<float>& value);

// The fields of one CSV record; nullopt when a quote is left open.
std::optional<std::vector<std::string>> csv_fields(const std::string& line);

// The records of a CSV text, blank lines skipped: each with the line it starts on and its
// fields (nullopt when its quote is never closed). A quoted field may span lines (RFC 4180).
struct CsvRecord {
  int line = 0;
  std::optional<std::vector<std::string>> fields;
};
std::vector<CsvRecord> csv_records(const std::string& text);

// A CSV file's header and rows, every row as wide as the header.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // The column of that name; -1 when there is none.
  int column(const std::string& name) const;
};

// Throws std::runtime_error naming `what` and the line for an empty text, an open quote or a
// row whose width is not the header's.
CsvTable parse_csv(const std::string& text, const std::string& what);
// The same from a file; throws std::runtime_error naming it when it does not read.
CsvTable read_csv_file(const std::string& path);

}  // namespace shr
