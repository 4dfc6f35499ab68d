#include "shr/common/child_process.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>

// Defined when a sanitizer runtime is linked (the fuzz build), null otherwise.
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace shr {

namespace {

// The child's message: a tag, the body's size (8 bytes), the body: the result or the error.
constexpr char kResult = 'R';
constexpr char kError = 'E';
constexpr size_t kHeaderSize = 1 + sizeof(uint64_t);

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

// Reads `size` bytes into `data`, fewer only where the pipe ends; how many, or -1 on a read
// error (errno says which).
ssize_t read_up_to(int fd, char* data, size_t size) {
  size_t got = 0;
  while (got < size) {
    const ssize_t n = ::read(fd, data + got, size - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return -1;
    if (n == 0) break;
    got += static_cast<size_t>(n);
  }
  return static_cast<ssize_t>(got);
}

struct Message {
  char tag = 0;
  std::string body;
  bool complete = false;  // the declared body whole, and nothing after it
};

// Reads the child's message to the pipe's end. The body is allocated once at its declared
// size: grown as it came, its copies would touch several times its megabytes.
Message receive(int fd, const std::string& name) {
  Message m;
  char header[kHeaderSize];
  ssize_t n = read_up_to(fd, header, kHeaderSize);
  if (n == static_cast<ssize_t>(kHeaderSize)) {
    uint64_t size;
    std::memcpy(&size, header + 1, sizeof size);
    m.tag = header[0];
    m.body.resize(size);
    n = read_up_to(fd, m.body.data(), size);
    char extra;
    m.complete = n == static_cast<ssize_t>(size) && read_up_to(fd, &extra, 1) == 0;
  }
  if (n < 0)
    throw std::runtime_error(name + ": cannot read the child process's result (" + std::strerror(errno) + ")");
  return m;
}

// The child dies by the signal itself, not by a crash handler of the parent's (a backtrace
// printer, a sanitizer's report followed by libFuzzer saving the input as the parent's crash).
void restore_default_crash_handling() {
  for (const int signal : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) std::signal(signal, SIG_DFL);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
}

[[noreturn]] void run_child(int fd, const std::string& name, const std::function<std::string()>& work) {
  restore_default_crash_handling();
  char header[kHeaderSize] = {kResult};
  std::string body;
  try {
    body = work();
  } catch (const std::runtime_error& e) {
    header[0] = kError;
    body = e.what();
  } catch (const std::exception& e) {
    header[0] = kError;
    body = name + ": " + e.what();
  } catch (...) {
    header[0] = kError;
    body = name + ": an exception that is not a std::exception";
  }
  const uint64_t size = body.size();
  std::memcpy(header + 1, &size, sizeof size);
  const bool sent = write_all(fd, header, kHeaderSize) && write_all(fd, body.data(), body.size());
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
  Message message;
  std::exception_ptr read_failure;  // rethrown after the wait, so that no child is left behind
  try {
    message = receive(fds[0], name);
  } catch (...) {
    read_failure = std::current_exception();
  }
  ::close(fds[0]);  // before the wait: a child still writing gets EPIPE and ends
  const int status = wait_for(child);

  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    throw ChildProcessDied(name + ": the child process was killed by signal " + std::to_string(signal) +
                               " (" + signal_text(signal) + ")",
                           "signal " + std::to_string(signal) + ", " + signal_text(signal));
  }
  if (read_failure) std::rethrow_exception(read_failure);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code != 0 || !message.complete || (message.tag != kResult && message.tag != kError)) {
    throw ChildProcessDied(name + ": the child process exited with status " + std::to_string(code) +
                               " and no result",
                           "exit status " + std::to_string(code) + ", no result");
  }
  if (message.tag == kError) throw std::runtime_error(message.body);
  return std::move(message.body);
}

}  // namespace shr
