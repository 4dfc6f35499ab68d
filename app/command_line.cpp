#include "command_line.h"

namespace shr::app {

namespace {
std::string& stored() {
  static std::string line;
  return line;
}
}  // namespace

void set_command_line(int argc, char** argv) {
  std::string& line = stored();
  line.clear();
  for (int i = 0; i < argc; ++i) line += (i ? " " : "") + std::string(argv[i]);
}

void set_command_line(const std::string& line) { stored() = line; }

const std::string& command_line() { return stored(); }

}  // namespace shr::app
