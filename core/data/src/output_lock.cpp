#include "shr/data/output_lock.h"

#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <stdexcept>

#include "shr/common/atomic_file.h"
#include "shr/common/json_file.h"

namespace shr {

namespace fs = std::filesystem;

namespace {

constexpr char kLockPrefix[] = ".shr-lock.";
constexpr char kLockFormat[] = "shr-lock";

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "localhost";
  return name;
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return text;
}

bool process_lives(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH; }

// What the lock file `other` says of this run.
struct OtherRun {
  std::string conflict;    // why it keeps this run out of the folder ("" when it does not)
  bool elsewhere = false;  // a run on another host (its temporaries look like a dead process's)
};

// The same run's lock (a shard's), another's, or a dead process's of this host, whose lock
// is then removed.
OtherRun other_run(const fs::path& other, const std::string& settings, const std::string& host) {
  try {
    const JsonDocument doc = read_json_file(other.string(), "an output folder's lock");
    const JsonValue root = doc.root();
    check_format(root, kLockFormat, 1);
    const long pid = root.at("pid").integer();
    const std::string its_host = root.at("host").text();
    if (its_host == host && !process_lives(pid)) {
      std::error_code ignored;
      fs::remove(other, ignored);
      return {};
    }
    if (root.at("settings").text() == settings) return {"", its_host != host};
    std::string why = "another run is writing into this folder (" + root.at("command").text() +
                      ", process " + std::to_string(pid) + " on " + its_host + ", since " +
                      root.at("started").text() +
                      "); wait for it to finish, or choose another folder";
    if (its_host != host) why += " (if that run is gone, remove " + other.string() + ")";
    return {why, its_host != host};
  } catch (const std::runtime_error& e) {
    return {std::string("a lock file this run cannot read is there (") + e.what() +
                "); remove it if no run is writing",
            true};
  }
}

}  // namespace

bool is_output_lock_name(const std::string& name) { return name.rfind(kLockPrefix, 0) == 0; }

OutputLock::OutputLock(const std::string& flag, const std::string& dir, const std::string& settings,
                       const std::string& command) {
  fs::create_directories(dir);
  const std::string host = host_name();
  const std::string mine = kLockPrefix + host + "." + std::to_string(::getpid());
  path_ = (fs::path(dir) / mine).string();
  write_json_file(path_,
                  {{"format", kLockFormat},
                   {"version", 1},
                   {"settings", settings},
                   {"command", command},
                   {"host", host},
                   {"pid", ::getpid()},
                   {"started", now_utc()}},
                  1);
  // After ours is there: of two runs starting at once, each sees the other's and neither writes.
  bool others_elsewhere = false;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!is_output_lock_name(name) || name == mine || is_temporary_file_name(name)) continue;
    const OtherRun other = other_run(e.path(), settings, host);
    if (!other.conflict.empty()) {
      std::error_code ignored;
      fs::remove(path_, ignored);
      throw std::runtime_error(flag + " " + dir + ": " + other.conflict);
    }
    others_elsewhere = others_elsewhere || other.elsewhere;
  }
  // A job of this run on another host may be writing: its process ids are not this host's.
  if (!others_elsewhere) remove_dead_writers_temporaries(dir);
}

OutputLock::~OutputLock() {
  std::error_code ignored;
  fs::remove(path_, ignored);
}

}  // namespace shr
