#include "shr/data/npy.h"

#include <gtest/gtest.h>

#include <cstring>

#include "test_support.h"

namespace shr {
namespace {

// A .npy file with a hand-written header and raw payload.
void write_raw_npy(const std::filesystem::path& path, const std::string& header,
                   const std::string& payload) {
  std::string h = header;
  while ((10 + h.size() + 1) % 64) h.push_back(' ');
  h.push_back('\n');
  std::string file = std::string("\x93NUMPY\x01\x00", 8);
  file.push_back(static_cast<char>(h.size() & 0xff));
  file.push_back(static_cast<char>(h.size() >> 8));
  test::write_text(path, file + h + payload);
}

template <typename T>
std::string bytes(std::initializer_list<T> values, bool big_endian = false) {
  std::string out;
  for (T v : values) {
    std::string b(sizeof(T), '\0');
    std::memcpy(b.data(), &v, sizeof(T));
    if (big_endian) std::reverse(b.begin(), b.end());
    out += b;
  }
  return out;
}

std::string error_of(const std::filesystem::path& path) {
  return test::error_message([&] { read_npy(path.string()); });
}

TEST(Npy, RoundTripsFloat32) {
  const auto dir = test::scratch_dir();
  NpyArray a{{2, 3, 4}, {}};
  for (int i = 0; i < 24; ++i) a.data.push_back(0.5f * i - 3.0f);
  write_npy((dir / "a.npy").string(), a);
  const NpyArray b = read_npy((dir / "a.npy").string());
  EXPECT_EQ(b.shape, a.shape);
  EXPECT_EQ(b.data, a.data);
  // numpy wants the preamble (magic, version, length, header) to be a multiple of 64 bytes
  // and the header to end with a newline.
  std::ifstream in(dir / "a.npy", std::ios::binary);
  std::string head(256, '\0');
  in.read(head.data(), 256);
  const size_t preamble =
      10 + static_cast<unsigned char>(head[8]) + 256 * static_cast<unsigned char>(head[9]);
  EXPECT_EQ(preamble % 64, 0u);
  EXPECT_EQ(head[preamble - 1], '\n');
  EXPECT_NE(head.find("'shape': (2, 3, 4), }"), std::string::npos);
  write_npy((dir / "b.npy").string(), NpyArray{{3}, {1, 2, 3}});
  std::ifstream one_d(dir / "b.npy", std::ios::binary);
  std::string bhead(128, '\0');
  one_d.read(bhead.data(), 128);
  EXPECT_NE(bhead.find("'shape': (3,), }"), std::string::npos);
}

TEST(Npy, ReadsWhatNumpyWritesInOtherDtypesAndOrders) {
  const auto dir = test::scratch_dir();
  write_raw_npy(dir / "f8.npy", "{'descr': '<f8', 'fortran_order': False, 'shape': (3,), }",
                bytes<double>({1.5, -2.0, 8.25}));
  EXPECT_EQ(read_npy((dir / "f8.npy").string()).data, (std::vector<float>{1.5f, -2.0f, 8.25f}));
  write_raw_npy(dir / "be.npy", "{'descr': '>f4', 'fortran_order': False, 'shape': (1, 2), }",
                bytes<float>({3.0f, -0.5f}, true));
  const NpyArray be = read_npy((dir / "be.npy").string());
  EXPECT_EQ(be.shape, (std::vector<size_t>{1, 2}));
  EXPECT_EQ(be.data, (std::vector<float>{3.0f, -0.5f}));
}

TEST(Npy, RejectsWhatItCannotReadWithTheReason) {
  const auto dir = test::scratch_dir();
  write_raw_npy(dir / "int.npy", "{'descr': '<i4', 'fortran_order': False, 'shape': (2,), }",
                bytes<int>({1, 2}));
  EXPECT_NE(error_of(dir / "int.npy").find("is not float32 or float64"), std::string::npos)
      << error_of(dir / "int.npy");
  write_raw_npy(dir / "f.npy", "{'descr': '<f4', 'fortran_order': True, 'shape': (2, 2), }",
                bytes<float>({1, 2, 3, 4}));
  EXPECT_NE(error_of(dir / "f.npy").find("Fortran order"), std::string::npos);
  write_raw_npy(dir / "short.npy", "{'descr': '<f4', 'fortran_order': False, 'shape': (4,), }",
                bytes<float>({1, 2}));
  EXPECT_NE(error_of(dir / "short.npy").find("truncated (8 of 16 bytes)"), std::string::npos)
      << error_of(dir / "short.npy");
  test::write_text(dir / "text.npy", "hello");
  EXPECT_NE(error_of(dir / "text.npy").find("not a NumPy .npy file"), std::string::npos);
  EXPECT_NE(error_of(dir / "missing.npy").find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace shr
