#include "shr/report/markdown.h"

#include <algorithm>
#include <stdexcept>

namespace shr {

namespace {

std::string cell(const std::string& text) {
  std::string escaped;
  for (char c : text) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
  return escaped;
}

std::string line(const std::vector<std::string>& cells) {
  std::string text = "|";
  for (const std::string& c : cells) text += " " + cell(c) + " |";
  return text + "\n";
}

// A line of a document that is a section's marker ("<!-- report: ..." or "<!-- end of report:
// ..."): its number (from 1), where it starts and where the next line starts, its text
// without its line ending.
struct MarkerLine {
  int number = 0;
  size_t start = 0, next = 0;
  std::string text;
};

std::vector<MarkerLine> marker_lines(const std::string& document) {
  std::vector<MarkerLine> markers;
  int number = 1;
  for (size_t start = 0; start < document.size(); ++number) {
    const size_t newline = document.find('\n', start);
    const size_t next = newline == std::string::npos ? document.size() : newline + 1;
    std::string text = document.substr(start, next - start);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    if (text.rfind("<!-- report: ", 0) == 0 || text.rfind("<!-- end of report: ", 0) == 0)
      markers.push_back({number, start, next, text});
    start = next;
  }
  return markers;
}

}  // namespace

std::string markdown_table(const MarkdownTable& table) {
  std::string text = line(table.header) + "|";
  for (size_t i = 0; i < table.header.size(); ++i) text += "---|";
  text += "\n";
  for (const std::vector<std::string>& row : table.rows) {
    if (row.size() != table.header.size())
      throw std::invalid_argument("a Markdown row of " + std::to_string(row.size()) + " cells under a header of " +
                                  std::to_string(table.header.size()));
    text += line(row);
  }
  return text;
}

std::string replace_marked_section(const std::string& document, const std::string& name,
                                   const std::string& content) {
  const std::string begin = "<!-- report: " + name + " -->", end = "<!-- end of report: " + name + " -->";
  const std::vector<MarkerLine> markers = marker_lines(document);
  std::vector<MarkerLine> begins, ends;
  for (const MarkerLine& m : markers) {
    if (m.text == begin) begins.push_back(m);
    if (m.text == end) ends.push_back(m);
  }
  if (begins.empty()) throw std::invalid_argument("no line '" + begin + "'");
  if (begins.size() > 1)
    throw std::invalid_argument("the section '" + name + "' is marked twice: '" + begin + "' on lines " +
                                std::to_string(begins[0].number) + " and " + std::to_string(begins[1].number));
  const MarkerLine& b = begins.front();
  const auto e = std::find_if(ends.begin(), ends.end(), [&](const MarkerLine& m) { return m.number > b.number; });
  if (e == ends.end())
    throw std::invalid_argument("no line '" + end + "' after '" + begin + "' (line " + std::to_string(b.number) + ")");
  const std::string section = "the section '" + name + "' (lines " + std::to_string(b.number) + " to " +
                              std::to_string(e->number) + ")";
  for (const MarkerLine& m : ends)
    if (m.number != e->number)
      throw std::invalid_argument("a stray '" + end + "' on line " + std::to_string(m.number) + ", outside " + section);
  for (const MarkerLine& m : markers)
    if (m.number > b.number && m.number < e->number)
      throw std::invalid_argument("line " + std::to_string(m.number) + ", '" + m.text + "', is a marker inside " + section);
  // A CRLF document stays CRLF: the section's lines end as its start marker's does.
  const bool crlf = b.next >= 2 && document.compare(b.next - 2, 2, "\r\n") == 0;
  std::string body;
  for (char c : content) body += c == '\n' && crlf ? std::string("\r\n") : std::string(1, c);
  if (!body.empty() && body.back() != '\n') body += crlf ? "\r\n" : "\n";
  return document.substr(0, b.next) + body + document.substr(e->start);
}

}  // namespace shr
