#include "shr/report/markdown.h"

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
  const std::string begin = "<!-- report: " + name + " -->\n", end = "<!-- end of report: " + name + " -->";
  const size_t b = document.find(begin);
  if (b == std::string::npos) throw std::invalid_argument("no line '" + begin.substr(0, begin.size() - 1) + "'");
  const size_t e = document.find(end, b);
  if (e == std::string::npos) throw std::invalid_argument("no line '" + end + "' after '" + begin.substr(0, begin.size() - 1) + "'");
  std::string body = content;
  if (!body.empty() && body.back() != '\n') body += '\n';
  return document.substr(0, b + begin.size()) + body + document.substr(e);
}

}  // namespace shr
