// `--readme FILE --readme-section NAME` of the commands whose output the README shows (report,
// ablation): the section between FILE's markers for NAME (markdown.h) rewritten with it, so
// that the README's results are made by the command, never copied by hand.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace shr::app {

struct ReadmeSection {
  std::string path, name;
  bool asked() const { return !path.empty(); }
};

void add_readme_section_options(CLI::App& c, ReadmeSection& readme);

// Rewrites the section atomically and says so (unless quiet). Throws std::runtime_error
// naming the file when it does not read or lacks the markers.
void rewrite_readme_section(const ReadmeSection& readme, const std::string& content, bool quiet = false);

}  // namespace shr::app
