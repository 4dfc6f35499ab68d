// Markdown for the report: tables, and the sections of another document (the README) that a
// report rewrites between its markers.
#pragma once

#include <string>
#include <vector>

namespace shr {

struct MarkdownTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as wide as the header
};

// A GitHub-flavoured table ("| a | b |", "|---|---|", ...); '|' in a cell is escaped. Throws
// std::invalid_argument for a row wider or narrower than the header.
std::string markdown_table(const MarkdownTable& table);

// `document` with what lies between the lines "<!-- report: NAME -->" and
// "<!-- end of report: NAME -->" replaced by `content` (the markers stay; a CRLF document's
// section CRLF too). Throws std::invalid_argument naming the marker when either is missing or
// they are out of order, and naming the lines when they are ambiguous: the section marked
// twice, an end marker of NAME outside it, another marker inside it.
std::string replace_marked_section(const std::string& document, const std::string& name,
                                   const std::string& content);

}  // namespace shr
