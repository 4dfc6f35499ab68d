// The command line a run was started with, for the provenance of what it writes.
#pragma once

#include <string>

namespace shr::app {

void set_command_line(int argc, char** argv);
void set_command_line(const std::string& line);
const std::string& command_line();  // arguments joined by spaces

}  // namespace shr::app
