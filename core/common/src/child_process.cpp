#include "shr/common/child_process.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

// Defined when a sanitizer runtime is linked (the fuzz build), null otherwise.
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace shr {

namespace {

// The child's message starts with one of these; the rest is the result or the error.
constexpr char kResult = 'R';
constexpr char kError = 'E';

bool write_all(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

// Reads `fd` to its end; false on a read error.
bool read_all(int fd, std::string& out) {
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) return true;
    out.append(buffer, static_cast<size_t>(n));
  }
}

// The child dies by the signal itself, not by a crash handler of the parent's (a backtrace
// printer, a sanitizer's report followed by libFuzzer saving the input as the parent's crash).
void restore_default_crash_handling() {
  for (const int signal : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) std::signal(signal, SIG_DFL);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
}

[[noreturn]] void run_child(int fd, const std::string& name, const std::function<std::string()>& work) {
  restore_default_crash_handling();
  char tag = kResult;
  std::string body;
  try {
    body = work();
  } catch (const std::runtime_error& e) {
    tag = kError;
    body = e.what();
  } catch (const std::exception& e) {
    tag = kError;
    body = name + ": " + e.what();
  } catch (...) {
    tag = kError;
    body = name + ": an exception that is not a std::exception";
  }
  const bool sent = write_all(fd, &tag, 1) && write_all(fd, body.data(), body.size());
  ::_exit(sent ? 0 : 1);
}

std::string signal_text(int signal) {
  std::string text = ::strsignal(signal);
  if (!text.empty()) text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return text;
}

int wait_for(pid_t child) {
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

}  // namespace

std::string run_in_child_process(const std::string& name, const std::function<std::string()>& work) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(name + ": cannot start a child process (" + std::strerror(errno) + ")");
  // A child that calls exit() after all (a library giving up) must not write the parent's
  // buffered output a second time.
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) {
    const int error = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(name + ": cannot start a child process (" + std::strerror(error) + ")");
  }
  if (child == 0) {
    ::close(fds[0]);
    run_child(fds[1], name, work);
  }
  ::close(fds[1]);
  std::string message;
  const bool read = read_all(fds[0], message);
  const int read_error = errno;
  ::close(fds[0]);  // before the wait: a child still writing gets EPIPE and ends
  const int status = wait_for(child);

  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    throw ChildProcessDied(name + ": the child process was killed by signal " + std::to_string(signal) +
                               " (" + signal_text(signal) + ")",
                           "signal " + std::to_string(signal) + ", " + signal_text(signal));
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (!read)
    throw std::runtime_error(name + ": cannot read the child process's result (" +
                             std::strerror(read_error) + ")");
  if (code != 0 || message.empty() || (message[0] != kResult && message[0] != kError)) {
    throw ChildProcessDied(name + ": the child process exited with status " + std::to_string(code) +
                               " and no result",
                           "exit status " + std::to_string(code) + ", no result");
  }
  if (message[0] == kError) throw std::runtime_error(message.substr(1));
  message.erase(0, 1);
  return message;
}

}  // namespace shr
