#include "shr/data/npy.h"

#include "shr/common/atomic_file.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <numeric>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "shr/common/excerpt.h"
#include "shr/common/input_file.h"
#include "shr/common/limits.h"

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

// The header's shape tuple, "(19, 80, 80)" or "(3,)": whole numbers only (a "-1" is refused,
// not read as 1), their product checked against limits::kMaxArrayElements as it is formed so
// that it can neither overflow nor ask for more than the cap.
std::vector<size_t> parse_shape(const std::string& text, const std::string& path) {
  const auto bad = [&](const std::string& why) {
    throw std::runtime_error(path + ": .npy header's 'shape' (" + excerpt(text) + ") " + why);
  };
  std::vector<size_t> shape;
  size_t product = 1;
  std::istringstream items(text);
  for (std::string d; std::getline(items, d, ',');) {
    d.erase(0, d.find_first_not_of(" \t"));
    d.erase(d.find_last_not_of(" \t") + 1);
    if (d.empty() && items.eof() && !shape.empty()) break;  // Python's "(3,)"
    if (d.empty() || d.size() > 12 || d.find_first_not_of("0123456789") != std::string::npos)
      bad("holds '" + excerpt(d, 12) + "', not a dimension of 0 or more");
    shape.push_back(std::stoull(d));
    if (shape.back() > 0 && product > limits::kMaxArrayElements / shape.back())
      bad("declares more than " + std::to_string(limits::kMaxArrayElements) + " values");
    product *= shape.back();
  }
  if (shape.empty()) bad("is empty");
  return shape;
}

// The bytes left after the header: a declared shape the file cannot hold is refused before
// anything is allocated for it.
size_t bytes_left(std::ifstream& in) {
  const std::streampos here = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streampos end = in.tellg();
  in.seekg(here);
  return here < 0 || end < here ? 0 : static_cast<size_t>(end - here);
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
  if (!check_input_file(path, limits::kMaxNpyFileBytes, "a .npy file")) throw std::runtime_error(path + ": cannot open");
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
  if (length > bytes_left(in)) throw std::runtime_error(path + ": .npy header is truncated");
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
  const size_t count = element_count(out.shape), bytes = count * (kind == "f4" ? 4 : 8);
  if (bytes_left(in) < bytes) {
    throw std::runtime_error(path + ": .npy data is truncated (" + std::to_string(bytes_left(in)) +
                             " of " + std::to_string(bytes) + " bytes)");
  }
  out.data.resize(count);
  const bool swap = (order == '>') == little_endian_host();
  if (kind == "f4") {
    read_values<float>(in, out, swap, path);
  } else {
    read_values<double>(in, out, swap, path);
  }
  return out;
}

}  // namespace shr
