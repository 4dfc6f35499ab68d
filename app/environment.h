// The environment variables the tools read, as --help's footer lists them (CTest's
// cli.environment_is_documented checks that every SHR_ variable the code reads is listed here and
// in the README).
#pragma once

#include <string>

namespace shr::app {

// "Environment:" and one line per variable: what it sets, and the value it gives now where
// it names a file or folder.
std::string environment_help();

}  // namespace shr::app
