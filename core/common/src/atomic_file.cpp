#include "shr/common/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstdio>  // renameat2 (glibc, _GNU_SOURCE)
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <regex>
#include <stdexcept>
#include <unistd.h>

#include "shr/common/fnv1a.h"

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

// 16 hex digits of the FNV-1a hash of a file's bytes: a name for the file's contents (no
// security rests on it; a collision would only keep an old data file).
std::string content_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read back what was written");
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const uint64_t h = fnv1a(bytes);
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

// STEM + EXTENSION or STEM.<16 hex> + EXTENSION: a data file `write_described_file` wrote.
bool is_data_file_of(const std::string& name, const std::string& stem, const std::string& extension) {
  static const std::regex hash_part("\\.[0-9a-f]{16}");
  if (name.size() < stem.size() + extension.size() || name.rfind(stem, 0) != 0 ||
      name.compare(name.size() - extension.size(), extension.size(), extension) != 0)
    return false;
  const std::string middle = name.substr(stem.size(), name.size() - stem.size() - extension.size());
  return middle.empty() || std::regex_match(middle, hash_part);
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

std::string write_described_file(const std::string& description_path, const std::string& extension,
                                 const std::function<void(const std::string&)>& write_data,
                                 const std::function<void(const std::string&)>& write_description) {
  namespace fs = std::filesystem;
  const fs::path folder = folder_of(description_path);
  const std::string stem = fs::path(description_path).stem().string();
  const std::string temporary = temporary_beside((folder / (stem + extension)).string());
  std::string name;
  bool existed = false;
  try {
    write_data(temporary);
    name = stem + "." + content_hash(temporary) + extension;
    existed = fs::exists(folder / name);  // the same bytes: the file stays as it is
    sync_to_disk(temporary);
    if (std::rename(temporary.c_str(), (folder / name).c_str()) != 0)
      throw std::runtime_error((folder / name).string() + ": cannot write (" + std::strerror(errno) + ")");
    sync_to_disk(folder.string());
    write_description(name);
  } catch (...) {
    std::remove(temporary.c_str());
    if (!name.empty() && !existed) std::remove((folder / name).c_str());
    throw;
  }
  // Older data, and what writers of this pair killed before their rename left.
  const std::string description_name = fs::path(description_path).filename().string();
  const auto left_by_a_killed_writer = [&](const std::string& other) {
    return is_temporary_file_name(other) && (other.rfind(stem + extension + kTemporaryMark, 0) == 0 ||
                                             other.rfind(description_name + kTemporaryMark, 0) == 0);
  };
  std::error_code error;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, error)) {
    const std::string other = e.path().filename().string();
    if (other != name && (is_data_file_of(other, stem, extension) || left_by_a_killed_writer(other)))
      fs::remove(e.path(), error);
  }
  return name;
}

}  // namespace shr
