#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace shr::app {

namespace {
bool& progress_quiet() {
  static bool quiet = false;
  return quiet;
}
}  // namespace

void set_progress_quiet(bool quiet) { progress_quiet() = quiet; }

Progress::Progress(std::string what, int total)
    : what_(std::move(what)),
      total_(total),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

void Progress::advance() {
  const std::lock_guard<std::mutex> lock(mutex_);
  draw(++done_, false);
}

void Progress::advance_to(int done) {
  const std::lock_guard<std::mutex> lock(mutex_);
  draw(done_ = done, false);
}

void Progress::set_note(std::string note) {
  const std::lock_guard<std::mutex> lock(mutex_);
  note_ = std::move(note);
}

void Progress::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  draw(done_, true);
}

void Progress::draw(int done, bool final) {
  if (progress_quiet()) return;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = seconds > 0 ? done / seconds : 0.0;
  const int tenth = total_ > 0 ? 10 * done / total_ : 10;
  if (!tty_ && tenth == last_tenth_) return;  // a log gets a line per tenth, no repeats
  last_tenth_ = tenth;
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? kWidth * done / total_ : kWidth;
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "%s%s [%s] %d/%d  %.1f s  %.1f/s%s%s", tty_ ? "\r" : "", what_.c_str(),
               bar.c_str(), done, total_, seconds, rate, note_.c_str(),
               tty_ && !final ? "" : "\n");
  std::fflush(stderr);
}

}  // namespace shr::app
