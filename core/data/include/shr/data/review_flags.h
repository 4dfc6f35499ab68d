// The flags and notes of an annotators' review (the viewer's dataset review keeps them in a
// CSV file: a header "id,flagged,note,..." and one row per sample), read where a command or
// the viewer needs them: which samples an annotator flagged, and why.
#pragma once

#include <map>
#include <string>

namespace shr {

struct Flag {
  bool flagged = false;
  std::string note;
};

// The flags and notes of a review CSV's text, by sample id. Throws std::runtime_error naming
// `what` and the line when it is not such a CSV; the CSVs of earlier versions, with fewer
// metric columns after the note, read as well.
std::map<std::string, Flag> parse_review_flags(const std::string& csv, const std::string& what);

// The same from a file; throws std::runtime_error naming it when it cannot be read.
std::map<std::string, Flag> read_review_flags(const std::string& path);

}  // namespace shr
