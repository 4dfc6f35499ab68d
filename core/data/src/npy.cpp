#include "shr/data/npy.h"

#include "shr/common/atomic_file.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <numeric>
#include <regex>
#include <stdexcept>

namespace shr {

namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr size_t kMagicSize = 6;

bool little_endian_host() {
  const uint16_t one = 1;
  return *reinterpret_cast<const uint8_t*>(&one) == 1;
}

template <typename T>
T byte_swapped(T v) {
  uint8_t* b = reinterpret_cast<uint8_t*>(&v);
  for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  return v;
}

size_t element_count(const std::vector<size_t>& shape) {
  return std::accumulate(shape.begin(), shape.end(), size_t{1}, std::multiplies<>());
}

std::vector<size_t> parse_shape(const std::string& text, const std::string& path) {
  std::vector<size_t> shape;
  const std::regex number("\\d+");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
       it != std::sregex_iterator(); ++it) {
    shape.push_back(std::stoull(it->str()));
  }
  if (shape.empty()) throw std::runtime_error(path + ": .npy header has an empty shape");
  return shape;
}

template <typename T>
void read_values(std::ifstream& in, NpyArray& out, bool swap, const std::string& path) {
  std::vector<T> raw(out.data.size());
  in.read(reinterpret_cast<char*>(raw.data()),
          static_cast<std::streamsize>(raw.size() * sizeof(T)));
  if (static_cast<size_t>(in.gcount()) != raw.size() * sizeof(T)) {
    throw std::runtime_error(path + ": .npy data is truncated (" + std::to_string(in.gcount()) +
                             " of " + std::to_string(raw.size() * sizeof(T)) + " bytes)");
  }
  for (size_t i = 0; i < raw.size(); ++i) {
    out.data[i] = static_cast<float>(swap ? byte_swapped(raw[i]) : raw[i]);
  }
}

}  // namespace

void write_npy(const std::string& path, const NpyArray& array) {
  if (element_count(array.shape) != array.data.size()) {
    throw std::invalid_argument(path + ": array shape does not match its data");
  }
  std::string shape;
  for (size_t i = 0; i < array.shape.size(); ++i)
    shape += (i ? ", " : "") + std::to_string(array.shape[i]);
  if (array.shape.size() == 1) shape += ",";  // Python's one-element tuple: "(3,)"
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + shape + "), }";
  // Pad with spaces so that magic + version + length + header is a multiple of 64.
  const size_t unpadded = kMagicSize + 2 + 2 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  write_file_atomically(path, [&](std::ostream& out) {
    const uint16_t length = static_cast<uint16_t>(header.size());
    out.write(kMagic, kMagicSize);
    out.put(1).put(0);
    out.put(static_cast<char>(length & 0xff)).put(static_cast<char>(length >> 8));
    out << header;
    for (float v : array.data) {
      const float le = little_endian_host() ? v : byte_swapped(v);
      out.write(reinterpret_cast<const char*>(&le), sizeof le);
    }
  });
}

NpyArray read_npy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  char magic[kMagicSize + 2] = {};
  in.read(magic, sizeof magic);
  if (in.gcount() != sizeof magic || std::memcmp(magic, kMagic, kMagicSize) != 0) {
    throw std::runtime_error(path + ": not a NumPy .npy file");
  }
  const int major = static_cast<uint8_t>(magic[kMagicSize]);
  size_t length = 0;
  if (major == 1) {
    uint8_t b[2] = {};
    in.read(reinterpret_cast<char*>(b), 2);
    length = b[0] | (b[1] << 8);
  } else if (major == 2 || major == 3) {
    uint8_t b[4] = {};
    in.read(reinterpret_cast<char*>(b), 4);
    length = b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<size_t>(b[3]) << 24);
  } else {
    throw std::runtime_error(path + ": .npy format version " + std::to_string(major) +
                             " is not supported");
  }
  std::string header(length, '\0');
  in.read(header.data(), static_cast<std::streamsize>(length));
  if (static_cast<size_t>(in.gcount()) != length) {
    throw std::runtime_error(path + ": .npy header is truncated");
  }
  std::smatch m;
  if (!std::regex_search(header, m, std::regex("'descr':\\s*'([<>|=])([a-z])(\\d+)'"))) {
    throw std::runtime_error(path + ": .npy header has no 'descr'");
  }
  const char order = m[1].str()[0];
  const std::string kind = m[2].str() + m[3].str();
  if (kind != "f4" && kind != "f8") {
    throw std::runtime_error(path + ": .npy dtype '" + m[0].str().substr(9) +
                             "' is not float32 or float64");
  }
  if (std::regex_search(header, std::regex("'fortran_order':\\s*True"))) {
    throw std::runtime_error(path + ": .npy array is in Fortran order; save it in C order");
  }
  if (!std::regex_search(header, m, std::regex("'shape':\\s*\\(([^)]*)\\)"))) {
    throw std::runtime_error(path + ": .npy header has no 'shape'");
  }
  NpyArray out;
  out.shape = parse_shape(m[1].str(), path);
  out.data.resize(element_count(out.shape));
  const bool swap = (order == '>') == little_endian_host();
  if (kind == "f4") {
    read_values<float>(in, out, swap, path);
  } else {
    read_values<double>(in, out, swap, path);
  }
  return out;
}

}  // namespace shr
