#include "shr/common/atomic_file.h"

#include <atomic>
#include <cstdio>  // renameat2 (glibc, _GNU_SOURCE)
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <unistd.h>

namespace shr {

namespace {

constexpr char kTemporaryMark[] = ".tmp-";

// A name beside `path` that no other writer (thread or process) picks at the same time.
std::string temporary_beside(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + kTemporaryMark + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

std::string folder_of(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

// Staging folders of `dir` that a writer killed before its exchange left behind.
void remove_abandoned_staging(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const fs::path parent = folder_of(dir.string());
  std::error_code error;
  for (const fs::directory_entry& e : fs::directory_iterator(parent, error)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(dir.filename().string() + kTemporaryMark, 0) == 0 && is_temporary_file_name(name))
      fs::remove_all(e.path(), error);
  }
}

}  // namespace

void sync_to_disk(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: a file system without fsync
  const int error = errno;
  ::close(fd);
  if (!ok) throw std::runtime_error(path + ": cannot write (" + std::strerror(error) + ")");
}

bool is_temporary_file_name(const std::string& name) {
  static const std::regex pattern(".+\\.tmp-[0-9]+-[0-9]+");
  return std::regex_match(name, pattern);
}

void write_via_temporary_path(const std::string& path,
                              const std::function<void(const std::string&)>& write) {
  const std::string temporary = temporary_beside(path);
  try {
    write(temporary);
    sync_to_disk(temporary);
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
      throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  sync_to_disk(folder_of(path));
}

void write_folder_atomically(const std::string& dir,
                             const std::function<void(const std::string&)>& write) {
  namespace fs = std::filesystem;
  fs::path target = fs::path(dir).lexically_normal();
  if (!target.has_filename()) target = target.parent_path();  // "out/checkpoint/"
  remove_abandoned_staging(target);
  const std::string staging = temporary_beside(target.string());
  try {
    fs::create_directories(staging);
    write(staging);
    for (const fs::directory_entry& e : fs::directory_iterator(staging))
      if (e.is_regular_file()) sync_to_disk(e.path().string());
    sync_to_disk(staging);
    const bool exchanged = fs::exists(target) && ::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD,
                                                             target.c_str(), RENAME_EXCHANGE) == 0;
    if (!exchanged && std::rename(staging.c_str(), target.c_str()) != 0)
      throw std::runtime_error(dir + ": cannot write (" + std::strerror(errno) + ")");
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
    throw;
  }
  sync_to_disk(folder_of(target.string()));
  std::error_code ignored;
  fs::remove_all(staging, ignored);  // the previous folder, after the exchange
}

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  write_via_temporary_path(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw std::runtime_error(path + ": cannot write (cannot create " + temporary + ")");
    write(out);
    out.close();
    if (!out) throw std::runtime_error(path + ": cannot write (the disk may be full)");
  });
}

}  // namespace shr
