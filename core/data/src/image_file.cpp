#include "shr/data/image_file.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "shr/common/atomic_file.h"
#include "shr/common/limits.h"

namespace shr {

namespace {

uint32_t big_endian(const unsigned char* b, int bytes) {
  uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | b[i];
  return v;
}

// PNG: the 8-byte signature, then the IHDR chunk (length, "IHDR", width, height).
std::optional<cv::Size> png_size(std::ifstream& in) {
  std::array<unsigned char, 24> b{};
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(b.data()), b.size())) return std::nullopt;
  if (std::string(reinterpret_cast<const char*>(b.data()) + 12, 4) != "IHDR") return std::nullopt;
  const uint32_t w = big_endian(&b[16], 4), h = big_endian(&b[20], 4);
  // PNG's own limit is 2^31 - 1 a side; larger values are a corrupt header: keep them refused.
  const auto side = [](uint32_t v) { return static_cast<int>(std::min<uint32_t>(v, INT32_MAX)); };
  return cv::Size(side(w), side(h));
}

// JPEG: walk the segments after SOI to the first start-of-frame (SOF0-SOF15 but DHT, JPG
// and DAC), whose payload holds precision, height, width.
std::optional<cv::Size> jpeg_size(std::ifstream& in) {
  in.seekg(2);
  unsigned char m[4];
  while (in.read(reinterpret_cast<char*>(m), 2)) {
    if (m[0] != 0xFF) return std::nullopt;
    if (m[1] == 0xFF) {  // fill byte: the marker follows
      in.seekg(-1, std::ios::cur);
      continue;
    }
    if (m[1] == 0xD8 || m[1] == 0x01 || (m[1] >= 0xD0 && m[1] <= 0xD7)) continue;  // no payload
    if (!in.read(reinterpret_cast<char*>(m + 2), 2)) return std::nullopt;
    const uint32_t length = big_endian(m + 2, 2);
    if (length < 2) return std::nullopt;
    const bool sof = m[1] >= 0xC0 && m[1] <= 0xCF && m[1] != 0xC4 && m[1] != 0xC8 && m[1] != 0xCC;
    if (sof) {
      unsigned char f[5];
      if (!in.read(reinterpret_cast<char*>(f), 5)) return std::nullopt;
      return cv::Size(static_cast<int>(big_endian(f + 3, 2)), static_cast<int>(big_endian(f + 1, 2)));
    }
    in.seekg(length - 2, std::ios::cur);
  }
  return std::nullopt;
}

}  // namespace

std::optional<cv::Size> image_header_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[8] = {};
  if (!in.read(reinterpret_cast<char*>(magic), sizeof magic)) return std::nullopt;
  if (std::string(reinterpret_cast<const char*>(magic), 8) == "\x89PNG\r\n\x1a\n") return png_size(in);
  if (magic[0] == 0xFF && magic[1] == 0xD8) return jpeg_size(in);
  return std::nullopt;
}

void check_image_size(const std::string& path) {
  if (const auto size = image_header_size(path)) {
    const long long pixels = static_cast<long long>(size->width) * size->height;
    if (size->width > limits::kMaxImageSide || size->height > limits::kMaxImageSide ||
        pixels > limits::kMaxImagePixels) {
      throw std::runtime_error(path + ": the image is " + std::to_string(size->width) + "x" +
                               std::to_string(size->height) + " pixels; at most " +
                               std::to_string(limits::kMaxImageSide) + " a side and " +
                               std::to_string(limits::kMaxImagePixels) + " in all are read");
    }
  }
}

cv::Mat read_rgb_image(const std::string& path) {
  check_image_size(path);
  cv::Mat bgr;
  try {
    bgr = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    return {};  // a format whose header we do not read, past OpenCV's own limit
  }
  cv::Mat rgb;
  if (!bgr.empty()) cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

void write_image_atomically(const std::string& path, const cv::Mat& rgb) {
  cv::Mat bgr;  // a new buffer: converting into a copy of `rgb`'s header would swap its pixels
  if (rgb.channels() == 3) cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  else bgr = rgb;
  std::vector<uchar> bytes;
  bool encoded = false;
  try {
    encoded = cv::imencode(std::filesystem::path(path).extension().string(), bgr, bytes);
  } catch (const cv::Exception&) {
    encoded = false;
  }
  if (!encoded)
    throw std::runtime_error(path + ": cannot write the image (check the .png extension)");
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  });
}

}  // namespace shr
