// A progress bar on stderr for long commands: redrawn in place on a terminal, a line every
// tenth of the way otherwise (logs, CI).
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace shr::app {

// --quiet: no progress bars from here on (errors still reach stderr).
void set_progress_quiet(bool quiet);

class Progress {
 public:
  Progress(std::string what, int total);
  // Thread-safe; call once per finished item.
  void advance();
  // Thread-safe: sets the count of finished items (when they finish in batches).
  void advance_to(int done);
  // A short text shown after the bar (a running figure), from the next redraw on.
  void set_note(std::string note);
  // Prints the final line: count, time, rate.
  void finish();

 private:
  void draw(int done, bool final);
  std::string what_, note_;
  int total_;
  int done_ = 0;
  int last_tenth_ = -1;
  bool tty_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace shr::app
