#include "array_bundle.h"

#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace shr::detail {

namespace {

// An entry: u32 name length, name, type, u32 rank, u64 dimensions, zeros up to a multiple of 8
// bytes (so that a reader can read values of any type in place), values (native order: the
// bundle never leaves the machine).
constexpr char kText = 't';
constexpr uint32_t kMaxRank = 8;
constexpr size_t kAlignment = alignof(double);

size_t padding(size_t offset) { return (kAlignment - offset % kAlignment) % kAlignment; }

template <typename T>
constexpr char type_of() {
  static_assert(std::is_same_v<T, int32_t> || std::is_same_v<T, float> || std::is_same_v<T, double>);
  return std::is_same_v<T, int32_t> ? 'i' : std::is_same_v<T, float> ? 'f' : 'd';
}

size_t element_size(char type) {
  switch (type) {
    case 'i': return sizeof(int32_t);
    case 'f': return sizeof(float);
    case 'd': return sizeof(double);
    case kText: return 1;
    default: return 0;
  }
}

template <typename T>
void append(std::string& bytes, T value) {
  bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
}

// Reads a bundle's bytes front to back; every read is checked against what is left.
class Cursor {
 public:
  Cursor(const std::string& bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  const char* take(size_t size) {
    if (size > bytes_.size() - at_) fail("it ends inside an entry");
    const char* data = bytes_.data() + at_;
    at_ += size;
    return data;
  }
  template <typename T>
  T take() {
    T value;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
  }
  size_t at() const { return at_; }
  bool done() const { return at_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(source_ + ": the reader's result is malformed (" + why + ", at byte " +
                             std::to_string(at_) + ")");
  }

 private:
  const std::string& bytes_;
  const std::string& source_;
  size_t at_ = 0;
};

}  // namespace

char* ArrayBundle::add_entry(const std::string& name, char type, const std::vector<uint64_t>& dims,
                             size_t size) {
  append(bytes_, static_cast<uint32_t>(name.size()));
  bytes_ += name;
  bytes_ += type;
  append(bytes_, static_cast<uint32_t>(dims.size()));
  for (const uint64_t d : dims) append(bytes_, d);
  bytes_.append(padding(bytes_.size()), '\0');
  entries_[name] = Entry{type, dims, bytes_.size(), size};
  bytes_.resize(bytes_.size() + size);
  return bytes_.data() + bytes_.size() - size;
}

template <typename T>
T* ArrayBundle::add(const std::string& name, const std::vector<uint64_t>& dims) {
  size_t count = 1;
  for (const uint64_t d : dims) count *= d;  // the reader checked its dimensions against the caps
  return reinterpret_cast<T*>(add_entry(name, type_of<T>(), dims, count * sizeof(T)));
}

void ArrayBundle::add_text(const std::string& name, const std::string& text) {
  text.copy(add_entry(name, kText, {text.size()}, text.size()), text.size());
}

ArrayBundle ArrayBundle::parse(std::string bytes, const std::string& source) {
  ArrayBundle bundle;
  bundle.bytes_ = std::move(bytes);
  bundle.source_ = source;
  Cursor in(bundle.bytes_, source);
  while (!in.done()) {
    const auto name_size = in.take<uint32_t>();
    const std::string name(in.take(name_size), name_size);
    Entry e{in.take<char>(), {}, 0, 0};
    size_t size = element_size(e.type);
    if (size == 0) in.fail("entry '" + name + "' has an unknown type");
    const auto rank = in.take<uint32_t>();
    if (rank > kMaxRank || (e.type == kText && rank != 1))
      in.fail("entry '" + name + "' has rank " + std::to_string(rank));
    for (uint32_t i = 0; i < rank; ++i) {
      const auto d = in.take<uint64_t>();
      if (d > 0 && size > (bundle.bytes_.size() - in.at()) / d)
        in.fail("entry '" + name + "' declares more values than it holds");
      size *= d;
      e.dims.push_back(d);
    }
    in.take(padding(in.at()));
    e.offset = in.at();
    e.size = size;
    in.take(size);
    if (!bundle.entries_.emplace(name, std::move(e)).second) in.fail("entry '" + name + "' comes twice");
  }
  return bundle;
}

const ArrayBundle::Entry& ArrayBundle::entry(const std::string& name, char type) const {
  const auto it = entries_.find(name);
  if (it == entries_.end() || it->second.type != type)
    throw std::runtime_error(source_ + ": the reader's result is malformed (no entry '" + name +
                             "' of type '" + type + "')");
  return it->second;
}

template <typename T>
std::vector<T> ArrayBundle::get(const std::string& name, std::vector<uint64_t>& dims) const {
  const Entry& e = entry(name, type_of<T>());
  dims = e.dims;
  std::vector<T> values(e.size / sizeof(T));
  if (e.size > 0) std::memcpy(values.data(), bytes_.data() + e.offset, e.size);
  return values;
}

std::string ArrayBundle::text(const std::string& name) const {
  if (!has(name)) return {};
  const Entry& e = entry(name, kText);
  return bytes_.substr(e.offset, e.size);
}

template int32_t* ArrayBundle::add(const std::string&, const std::vector<uint64_t>&);
template float* ArrayBundle::add(const std::string&, const std::vector<uint64_t>&);
template double* ArrayBundle::add(const std::string&, const std::vector<uint64_t>&);
template std::vector<int32_t> ArrayBundle::get(const std::string&, std::vector<uint64_t>&) const;
template std::vector<float> ArrayBundle::get(const std::string&, std::vector<uint64_t>&) const;
template std::vector<double> ArrayBundle::get(const std::string&, std::vector<uint64_t>&) const;

}  // namespace shr::detail
