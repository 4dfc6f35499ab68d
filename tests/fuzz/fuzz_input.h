// What every fuzz target shares: the input as text or as files in a folder of this process's
// own (for readers that take only a path), and the one rule of what a reader may throw.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace shr::fuzz {

inline std::string_view bytes(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A folder of this process's own (under TMPDIR, else /dev/shm, which is memory, else /tmp),
// removed at exit: parallel fuzzers (-jobs, -fork) each write their inputs into their own one.
class ScratchDir {
 public:
  ScratchDir() {
    const char* tmp = std::getenv("TMPDIR");
    const std::filesystem::path base = tmp                                   ? tmp
                                       : std::filesystem::exists("/dev/shm") ? "/dev/shm"
                                                                             : "/tmp";
    path_ = base / ("shr-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline const std::filesystem::path& scratch_dir() {
  static const ScratchDir dir;
  return dir.path();
}

// Writes `contents` to `name` in the scratch folder (replacing it); returns its path.
inline std::string write_file(const std::string& name, std::string_view contents) {
  const std::string path = (scratch_dir() / name).string();
  std::ofstream(path, std::ios::binary).write(contents.data(), contents.size());
  return path;
}

// An input of a reader that reads two files, the second named by or found beside the first:
// the bytes up to where `magic` (the second's file signature) first occurs, and the rest,
// so that a seed is the two files concatenated and the fuzzer mutates both.
inline std::pair<std::string_view, std::string_view> split_at(std::string_view input,
                                                              std::string_view magic) {
  const size_t at = std::min(input.find(magic), input.size());
  return {input.substr(0, at), input.substr(at)};
}

// Runs `read` on one input. A reader refuses a bad file by throwing std::runtime_error or
// std::invalid_argument (its documented errors, naming the file and the field); anything
// else escapes, so that libFuzzer reports it as a crash, as it does a sanitizer's report.
template <typename Read>
int run_reader(Read&& read) {
  try {
    read();
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

}  // namespace shr::fuzz
