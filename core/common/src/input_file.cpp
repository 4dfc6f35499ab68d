#include "shr/common/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace shr {

namespace {

// An open file descriptor, closed on every path out.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

const char* file_type(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "of another kind";
}

// Bytes in binary units: "64 MiB" for a whole number, else one decimal rounded up, so that a
// file one byte over its cap reads "256.1 MiB, more than the 256 MiB ...".
std::string byte_size(double bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  for (; bytes >= 1024 && u < 4; ++u) bytes /= 1024;
  char text[32];
  if (bytes == std::floor(bytes))
    std::snprintf(text, sizeof text, "%.0f %s", bytes, units[u]);
  else
    std::snprintf(text, sizeof text, "%.1f %s", std::ceil(bytes * 10) / 10, units[u]);
  return text;
}

void refuse_size(const std::string& path, double bytes, size_t max_bytes, std::string_view kind) {
  throw std::runtime_error(path + ": " + byte_size(bytes) + ", more than the " +
                           byte_size(static_cast<double>(max_bytes)) + " " + std::string(kind) +
                           " may hold");
}

// The file opened for reading once it is known to be a regular file within the cap; -1 when
// it cannot be opened. O_NONBLOCK: opening a FIFO without a writer returns at once.
int open_checked(const std::string& path, size_t max_bytes, std::string_view kind) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return -1;
  Descriptor guard(fd);
  struct stat st {};
  if (::fstat(fd, &st) != 0) return -1;
  if (!S_ISREG(st.st_mode))
    throw std::runtime_error(path + ": not a regular file (" + file_type(st.st_mode) + ")");
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    refuse_size(path, static_cast<double>(st.st_size), max_bytes, kind);
  return guard.release();
}

}  // namespace

bool check_input_file(const std::string& path, size_t max_bytes, std::string_view kind) {
  const Descriptor fd(open_checked(path, max_bytes, kind));
  return fd.get() >= 0;
}

std::optional<std::string> read_input_file(const std::string& path, size_t max_bytes,
                                           std::string_view kind) {
  const Descriptor fd(open_checked(path, max_bytes, kind));
  if (fd.get() < 0) return std::nullopt;
  std::string bytes;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(path + ": cannot read (" + std::strerror(errno) + ")");
    if (n == 0) return bytes;
    bytes.append(buffer, static_cast<size_t>(n));
    // A file that grows while it is read is held to the cap too.
    if (bytes.size() > max_bytes)
      refuse_size(path, static_cast<double>(bytes.size()), max_bytes, kind);
  }
}

}  // namespace shr
