// Running a function in a child process, so that a library that crashes on an untrusted file
// takes only the child with it. Debian's libhdf5 1.10.8 (under the BFM .h5 loader, and under
// matio's MATLAB v7.3 files) reads through a NULL pointer and leaks on crafted files; in
// process, `--model crafted.h5` would kill the viewer and everything the user had open.
//
// The child is a fork(): it runs `work`, writes what it returned (or what it threw) to a pipe
// and ends with _exit, so that no atexit handler, static destructor, LeakSanitizer check or
// stdio buffer of the parent runs or is flushed a second time in it. The parent reads the pipe
// to its end before it waits for the child, so a result larger than the pipe never deadlocks.
//
// Cost: a fork per call, and every page the child writes is copied or cleared for it. Loading
// the ICT-FaceKit BFM2017 model (8 MB of arrays) took 102 ms in process and 228 ms through a
// child (medians of 3 x 7 runs on the 2-core development VM, where a fork alone costs 9 ms and
// first touching memory 2.7 ms a MiB; not measured on other machines).
//
// No opt-out: to debug `work` under gdb, `set follow-fork-mode child`.
//
// Caveats. After fork only the calling thread exists in the child: `work` must not need a lock
// another thread of the parent may hold (malloc is safe; the readers that run here use
// libraries the parent no longer calls itself). Coverage inside the child is invisible to
// libFuzzer.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace shr {

// The child ended without a result: killed by a signal, or exited by itself. what() is
// "NAME: the child process was killed by signal 11 (segmentation fault)" or "NAME: the child
// process exited with status 3 and no result"; cause() is the part in brackets of the first,
// "signal 11, segmentation fault", or "exit status 3, no result".
class ChildProcessDied : public std::runtime_error {
 public:
  ChildProcessDied(const std::string& what, std::string cause)
      : std::runtime_error(what), cause_(std::move(cause)) {}
  const std::string& cause() const { return cause_; }

 private:
  std::string cause_;
};

// Runs `work` in a child process and returns the bytes it returned (any size, empty too).
// When `work` throws a std::runtime_error, its message comes back as a std::runtime_error;
// another exception's as "NAME: what()". Throws ChildProcessDied when the child died by a
// signal or exited without a result, and std::runtime_error "NAME: cannot start a child
// process (reason)" when fork or the pipe fails. `name` is what the work reads, for messages.
std::string run_in_child_process(const std::string& name, const std::function<std::string()>& work);

}  // namespace shr
