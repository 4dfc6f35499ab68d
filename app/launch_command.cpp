// shr launch --nproc N -- COMMAND...: N ranks of a data-parallel run on this machine, as
// torchrun starts them: each `shr COMMAND...` with RANK, LOCAL_RANK, WORLD_SIZE,
// LOCAL_WORLD_SIZE, MASTER_ADDR and MASTER_PORT set. When one rank fails the others are
// stopped, and the launch exits with the failed rank's status.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "shr/common/free_port.h"

namespace shr::app {

namespace {

struct LaunchOptions {
  int processes = 2;
  int port = 0;  // 0: one that is free now
  std::vector<std::string> command;
};

std::vector<pid_t> children;  // for the signal handler

// Ctrl-C or a job scheduler's SIGTERM reaches every rank.
void forward(int signal) {
  for (pid_t pid : children)
    if (pid > 0) kill(pid, signal);
}

[[noreturn]] void exec_rank(const std::string& self, const LaunchOptions& o, int rank) {
  const std::pair<const char*, std::string> env[] = {
      {"RANK", std::to_string(rank)},           {"LOCAL_RANK", std::to_string(rank)},
      {"WORLD_SIZE", std::to_string(o.processes)}, {"LOCAL_WORLD_SIZE", std::to_string(o.processes)},
      {"MASTER_ADDR", "127.0.0.1"},             {"MASTER_PORT", std::to_string(o.port)}};
  for (const auto& [name, value] : env) setenv(name, value.c_str(), 1);
  std::vector<char*> argv{const_cast<char*>("shr")};
  for (const std::string& a : o.command) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(self.c_str(), argv.data());
  std::fprintf(stderr, "shr launch: cannot run %s: %s\n", self.c_str(), std::strerror(errno));
  _exit(127);
}

// What a child's wait status says, and the status the launch exits with for it.
std::pair<std::string, int> outcome(int status) {
  if (WIFSIGNALED(status)) {
    const int s = WTERMSIG(status);
    return {std::string("was killed by signal ") + std::to_string(s) + " (" + strsignal(s) + ")",
            128 + s};
  }
  return {"exited with status " + std::to_string(WEXITSTATUS(status)), WEXITSTATUS(status)};
}

int launch(LaunchOptions o) {
  if (o.port == 0) o.port = free_loopback_port();
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  children.assign(o.processes, 0);
  struct sigaction action {};
  action.sa_handler = forward;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::fflush(stdout);
  for (int r = 0; r < o.processes; ++r) {
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(std::string("cannot start a process: ") + std::strerror(errno));
    if (pid == 0) exec_rank(self, o, r);
    children[r] = pid;
  }
  int running = o.processes, failed = 0;
  while (running > 0) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waiting for the ranks: ") + std::strerror(errno));
    }
    int rank = 0;
    while (rank < o.processes && children[rank] != pid) ++rank;
    if (rank == o.processes) continue;
    children[rank] = 0, --running;
    if (status == 0 || failed) continue;
    const auto [what, code] = outcome(status);
    failed = code;
    std::fprintf(stderr, "shr launch: rank %d of %d %s; stopping the others\n", rank, o.processes,
                 what.c_str());
    forward(SIGTERM);
  }
  return failed;
}

}  // namespace

void add_launch_command(CLI::App& cli) {
  auto o = std::make_shared<LaunchOptions>();
  CLI::App* c = cli.add_subcommand(
      "launch",
      "Run train-policy or train-detector as N data-parallel processes on this machine (shr launch --nproc 2 "
      "-- train-policy ...), as torchrun does: each rank is `shr COMMAND...` with RANK, "
      "LOCAL_RANK, WORLD_SIZE, LOCAL_WORLD_SIZE, MASTER_ADDR=127.0.0.1 and MASTER_PORT set; "
      "rank 0 alone prints and writes. When a rank fails the others are stopped and the launch "
      "exits with its status. Give each rank its share of the cores (--threads)");
  c->add_option("--nproc", o->processes, "Processes (ranks)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  c->add_option("--master-port", o->port, "Rank 0's port on 127.0.0.1 (default: a free one)")
      ->check(CLI::Range(1, 65535));
  c->add_option("COMMAND", o->command, "The shr command and its arguments, after --")->required();
  c->callback([o] {
    // Other commands would run N times over, each writing the same files.
    static const char* const ranked[] = {"train-policy", "train-detector"};
    if (std::find(std::begin(ranked), std::end(ranked), o->command.front()) == std::end(ranked))
      throw CLI::ValidationError("COMMAND", "'" + o->command.front() +
                                                "' does not run as the ranks of one run (train-policy "
                                                "and train-detector do); split a dataset with --shard I/N");
    const int status = launch(*o);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace shr::app
