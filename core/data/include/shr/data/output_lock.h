// One run at a time writes into an output folder (shr synth, occlude, maps, reconstruct). A
// run holds a lock file in the folder while it writes, DIR/.shr-lock.HOST.PID, naming its
// settings: every option but those that cannot change what it writes (--shard, --threads).
// A run with other settings is refused while the first one's process lives, so that two runs
// never mix their samples; the jobs of one run (its shards) share the folder. A lock whose
// process is gone (on this host) is removed, and so are the temporary files that killed
// writers left there (atomic_file.h), unless a job on another host holds the folder too (its
// process ids are not this host's to ask about).
#pragma once

#include <string>

namespace shr {

class OutputLock {
 public:
  // Takes `dir` (created when missing) for a run with these settings (any text: two runs
  // are the same run when theirs are equal) and this command line (named to a refused run).
  // Throws std::runtime_error "FLAG DIR: another run is writing into this folder (...)" when a
  // live run with other settings holds it, naming that run's command, process and host.
  OutputLock(const std::string& flag, const std::string& dir, const std::string& settings,
             const std::string& command);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Whether `name` is an output folder's lock file (never a user's file, nor a sample's).
bool is_output_lock_name(const std::string& name);

}  // namespace shr
