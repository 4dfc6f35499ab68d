#include "shr/common/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace shr {

namespace {

// A name beside `path` that no other writer (thread or process) picks at the same time.
std::string temporary_beside(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

}  // namespace

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  const std::string temporary = temporary_beside(path);
  try {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw std::runtime_error(path + ": cannot write (cannot create " + temporary + ")");
    write(out);
    out.close();
    if (!out) throw std::runtime_error(path + ": cannot write (the disk may be full)");
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
      throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
}

}  // namespace shr
