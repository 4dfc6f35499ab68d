#include "readme_section.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "shr/common/atomic_file.h"
#include "shr/report/markdown.h"

namespace shr::app {

void add_readme_section_options(CLI::App& c, ReadmeSection& readme) {
  auto* file = c.add_option("--readme", readme.path,
                            "Also rewrite a Markdown file's section between '<!-- report: NAME -->' and "
                            "'<!-- end of report: NAME -->' with this command's tables");
  auto* name = c.add_option("--readme-section", readme.name, "NAME of that section");
  file->needs(name);
  name->needs(file);
}

void rewrite_readme_section(const ReadmeSection& readme, const std::string& content, bool quiet) {
  std::ifstream in(readme.path, std::ios::binary);
  if (!in) throw std::runtime_error(readme.path + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  std::string updated;
  try {
    updated = replace_marked_section(text.str(), readme.name, content);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(readme.path + ": " + e.what());
  }
  write_file_atomically(readme.path, [&](std::ostream& out) { out << updated; });
  // What rewrites that were killed left beside it (NAME.tmp-PID-R of a process that is gone).
  const std::string folder = std::filesystem::path(readme.path).parent_path().string();
  remove_dead_writers_temporaries(folder.empty() ? "." : folder);
  if (!quiet) std::printf("rewrote the section '%s' of %s\n", readme.name.c_str(), readme.path.c_str());
}

}  // namespace shr::app
