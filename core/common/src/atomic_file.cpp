#include "shr/common/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>  // renameat2 (glibc, _GNU_SOURCE)
#include <cstdlib>
#include <cstring>
#include <ext/stdio_filebuf.h>  // an ostream over the temporary's descriptor
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <random>
#include <regex>
#include <stdexcept>

#include "shr/common/fnv1a.h"

namespace shr {

namespace {

constexpr char kTemporaryMark[] = ".tmp-";

// A name beside `path` that no other writer picks, and no one can plant beforehand:
// NAME.tmp-PID-R, R a random number (the PID tells a dead writer's leftovers from a live one's).
std::string temporary_name_beside(const std::string& path) {
  static std::mutex mutex;
  static std::mt19937_64 random{std::random_device{}()};
  const std::lock_guard<std::mutex> lock(mutex);
  return path + kTemporaryMark + std::to_string(::getpid()) + "-" + std::to_string(random() >> 1);
}

// The mode (and, where this process may give it, the owner) the replacement of `path` takes:
// those of the file it replaces. A file this user could not write in place is refused, so
// that a rewrite never does what an edit in place could not (replace a 0444 file, or another
// user's). A symbolic link at `path` is replaced, never followed: its target is left alone.
struct Replaced {
  bool existed = false;
  struct stat st {};
};
Replaced replaced_file(const std::string& path) {
  Replaced r;
  if (::lstat(path.c_str(), &r.st) != 0) return r;
  if (S_ISLNK(r.st.st_mode)) return r;
  if (!S_ISREG(r.st.st_mode))
    throw std::runtime_error(path + ": cannot write (it is not a regular file)");
  if (::faccessat(AT_FDCWD, path.c_str(), W_OK, AT_EACCESS) != 0)
    throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) +
                             "; the file is not writable by this user, so it is not replaced)");
  r.existed = true;
  return r;
}

// Creates a temporary file for `path` exclusively (O_EXCL | O_NOFOLLOW: never a file or link
// someone put there); returns its name and descriptor.
std::pair<std::string, int> create_exclusively_beside(const std::string& path) {
  for (int attempt = 0;; ++attempt) {
    std::string name = temporary_name_beside(path);
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) return {std::move(name), fd};
    if (errno != EEXIST || attempt == 16)
      throw std::runtime_error(path + ": cannot write (cannot create " + name + ": " +
                               std::strerror(errno) + ")");
  }
}

// The temporary file that is to replace `path`, with the replaced file's mode and owner.
std::pair<std::string, int> create_temporary_beside(const std::string& path) {
  const Replaced replaced = replaced_file(path);
  auto created = create_exclusively_beside(path);
  if (replaced.existed) {
    const struct stat& st = replaced.st;
    // A different owner is kept where this process may give it (root); elsewhere the new file
    // is this user's, as this user's edit in place of a file of the same group would leave it.
    if (st.st_uid != ::geteuid() || st.st_gid != ::getegid())
      (void)!::fchown(created.second, st.st_uid, st.st_gid);
    (void)!::fchmod(created.second, st.st_mode & 07777);
  }
  return created;
}

// Whether `name` is a temporary (NAME.tmp-PID-R) of a process that is gone.
bool is_dead_writers_temporary(const std::string& name) {
  if (!is_temporary_file_name(name)) return false;
  const size_t mark = name.rfind(kTemporaryMark);
  const long pid = std::strtol(name.c_str() + mark + sizeof kTemporaryMark - 1, nullptr, 10);
  return pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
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
    if (name.rfind(dir.filename().string() + kTemporaryMark, 0) == 0 &&
        is_dead_writers_temporary(name))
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
bool is_data_file_of(const std::string& name, const std::string& stem,
                     const std::string& extension) {
  static const std::regex hash_part("\\.[0-9a-f]{16}");
  if (name.size() < stem.size() + extension.size() || name.rfind(stem, 0) != 0 ||
      name.compare(name.size() - extension.size(), extension.size(), extension) != 0)
    return false;
  const std::string middle = name.substr(stem.size(), name.size() - stem.size() - extension.size());
  return middle.empty() || std::regex_match(middle, hash_part);
}

// Runs `write` (which fills `temporary`), flushes it and renames it onto `path`; on any
// failure the temporary is removed and `path` left as it was.
void commit_temporary(const std::string& path, const std::string& temporary,
                      const std::function<void()>& write) {
  try {
    write();
    sync_to_disk(temporary);
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
      throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  sync_to_disk(folder_of(path));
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

int remove_dead_writers_temporaries(const std::string& folder) {
  namespace fs = std::filesystem;
  int removed = 0;
  std::error_code error;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, error)) {
    if (!is_dead_writers_temporary(e.path().filename().string())) continue;
    std::error_code ignored;
    removed += fs::remove_all(e.path(), ignored) > 0;  // a link itself, never what it names
  }
  return removed;
}

bool is_temporary_file_name(const std::string& name) {
  static const std::regex pattern(".+\\.tmp-[0-9]+-[0-9]+");
  return std::regex_match(name, pattern);
}

void write_via_temporary_path(const std::string& path,
                              const std::function<void(const std::string&)>& write) {
  const auto created = create_temporary_beside(path);
  const std::string& temporary = created.first;
  ::close(created.second);  // the writer opens it by name; it exists, so O_TRUNC opens this file
  commit_temporary(path, temporary, [&] { write(temporary); });
}

void write_folder_atomically(const std::string& dir,
                             const std::function<void(const std::string&)>& write) {
  namespace fs = std::filesystem;
  fs::path target = fs::path(dir).lexically_normal();
  if (!target.has_filename()) target = target.parent_path();  // "out/checkpoint/"
  remove_abandoned_staging(target);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const std::string staging = temporary_name_beside(target.string());
  try {
    if (!fs::create_directory(staging))  // never a folder or link someone put there
      throw std::runtime_error(dir + ": cannot write (" + staging + " exists)");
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
  const auto [temporary, fd] = create_temporary_beside(path);
  commit_temporary(path, temporary, [&path, &write, fd = fd] {
    __gnu_cxx::stdio_filebuf<char> buffer(fd, std::ios::out | std::ios::binary);  // closes fd
    std::ostream out(&buffer);
    write(out);
    out.flush();
    if (!out || buffer.close() == nullptr)
      throw std::runtime_error(path + ": cannot write (the disk may be full)");
  });
}

std::string write_described_file(const std::string& description_path, const std::string& extension,
                                 const std::function<void(const std::string&)>& write_data,
                                 const std::function<void(const std::string&)>& write_description) {
  namespace fs = std::filesystem;
  const fs::path folder = folder_of(description_path);
  const std::string stem = fs::path(description_path).stem().string();
  const auto [temporary, fd] = create_exclusively_beside((folder / (stem + extension)).string());
  ::close(fd);  // the writer opens it by name
  std::string name;
  bool existed = false;
  try {
    write_data(temporary);
    name = stem + "." + content_hash(temporary) + extension;
    existed = fs::exists(folder / name);  // the same bytes: the file stays as it is
    sync_to_disk(temporary);
    if (std::rename(temporary.c_str(), (folder / name).c_str()) != 0)
      throw std::runtime_error((folder / name).string() + ": cannot write (" +
                               std::strerror(errno) + ")");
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
    return is_dead_writers_temporary(other) &&
           (other.rfind(stem + extension + kTemporaryMark, 0) == 0 ||
            other.rfind(description_name + kTemporaryMark, 0) == 0);
  };
  std::error_code error;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, error)) {
    const std::string other = e.path().filename().string();
    if (other != name &&
        (is_data_file_of(other, stem, extension) || left_by_a_killed_writer(other)))
      fs::remove(e.path(), error);
  }
  return name;
}

}  // namespace shr
