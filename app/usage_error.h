// The exit status of a command line CLI11 refused: 2, the convention for a usage error
// (CLI11's own codes, 105 for a bad value, 106 for an unknown option, ..., say nothing to a
// script); 0 for --help and --version; a command's own CLI::RuntimeError keeps its status.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace shr::app {

inline constexpr int kUsageErrorStatus = 2;

// Prints what CLI11 prints for `e` (the help, or the error) and returns the exit status.
inline int exit_status(const CLI::App& cli, const CLI::ParseError& e) {
  const int code = cli.exit(e);
  if (code == 0 || dynamic_cast<const CLI::RuntimeError*>(&e)) return code;
  return kUsageErrorStatus;
}

// For a first argument that is neither an option nor one of `cli`'s commands, the message that
// says so and lists the commands (CLI11 would say only that the argument was not expected);
// "" otherwise.
inline std::string unknown_command(const CLI::App& cli, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return {};
  const std::string name = argv[1];
  const auto commands = cli.get_subcommands([](const CLI::App*) { return true; });
  std::string names;
  for (const CLI::App* c : commands) {
    if (c->check_name(name)) return {};
    names += (names.empty() ? "" : ", ") + c->get_name();
  }
  return cli.get_name() + ": unknown command '" + name + "' (the commands: " + names + "; " +
         cli.get_name() + " --help says what each does)";
}

}  // namespace shr::app
