// Named arrays and texts packed into one byte string, and unpacked strictly: what a model
// reader running in a child process (shr/common/child_process.h) hands back to its parent,
// which builds the model from them (internal to core).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace shr::detail {

class ArrayBundle {
 public:
  // Room for `expected_bytes` (the file's size is a good guess): every byte the child process
  // writes is a page the kernel copies or clears for it, so the bundle is not grown by copies.
  explicit ArrayBundle(size_t expected_bytes = 0) { bytes_.reserve(expected_bytes); }

  // Adds an array of int32, float or double values with its dimensions (none: a scalar), row-
  // or column-major as the reader has them, and returns where its values go (valid until the
  // next add), for the reader to read them into.
  template <typename T>
  T* add(const std::string& name, const std::vector<uint64_t>& dims);
  void add_text(const std::string& name, const std::string& text);
  // The packed bundle, moved out (no copy of the megabytes).
  std::string bytes() && { return std::move(bytes_); }

  // The bundle `bytes` packs; throws std::runtime_error naming `source` (the file that was
  // read) when they are not exactly one bundle.
  static ArrayBundle parse(std::string bytes, const std::string& source);

  bool has(const std::string& name) const { return entries_.count(name) > 0; }
  // An array's values and dimensions; throws naming the source when there is no array of
  // that name and type.
  template <typename T>
  std::vector<T> get(const std::string& name, std::vector<uint64_t>& dims) const;
  // A text; empty when there is none.
  std::string text(const std::string& name) const;

 private:
  struct Entry {
    char type;
    std::vector<uint64_t> dims;
    size_t offset, size;  // of the values in bytes_
  };
  char* add_entry(const std::string& name, char type, const std::vector<uint64_t>& dims, size_t size);
  const Entry& entry(const std::string& name, char type) const;

  std::string bytes_;
  std::string source_;
  std::map<std::string, Entry> entries_;
};

}  // namespace shr::detail
