// The exit status of a command line CLI11 refused: 2, the convention for a usage error
// (CLI11's own codes, 105 for a bad value, 106 for an unknown option, ..., say nothing to a
// script); 0 for --help and --version; a command's own CLI::RuntimeError keeps its status.
#pragma once

#include <CLI/CLI.hpp>

namespace shr::app {

inline constexpr int kUsageErrorStatus = 2;

// Prints what CLI11 prints for `e` (the help, or the error) and returns the exit status.
inline int exit_status(const CLI::App& cli, const CLI::ParseError& e) {
  const int code = cli.exit(e);
  if (code == 0 || dynamic_cast<const CLI::RuntimeError*>(&e)) return code;
  return kUsageErrorStatus;
}

}  // namespace shr::app
