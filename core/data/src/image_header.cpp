#include "shr/data/image_header.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace shr {

namespace {

// Fixed-width numbers at an offset; nullopt past the end of the bytes.
struct Bytes {
  std::string_view b;

  bool has(size_t at, size_t n) const { return at <= b.size() && n <= b.size() - at; }
  bool starts(size_t at, std::string_view s) const {
    return has(at, s.size()) && b.substr(at, s.size()) == s;
  }
  unsigned char at(size_t i) const { return static_cast<unsigned char>(b[i]); }
  std::optional<uint32_t> big(size_t at, int n) const {
    if (!has(at, static_cast<size_t>(n))) return std::nullopt;
    uint32_t v = 0;
    for (int i = 0; i < n; ++i) v = (v << 8) | this->at(at + static_cast<size_t>(i));
    return v;
  }
  std::optional<uint32_t> little(size_t at, int n) const {
    if (!has(at, static_cast<size_t>(n))) return std::nullopt;
    uint32_t v = 0;
    for (int i = n - 1; i >= 0; --i) v = (v << 8) | this->at(at + static_cast<size_t>(i));
    return v;
  }
};

// A side as an int: values past INT_MAX (a corrupt header) stay refused by the caps.
int side(uint64_t v) { return static_cast<int>(std::min<uint64_t>(v, INT_MAX)); }

std::optional<cv::Size> size_of(std::optional<uint32_t> w, std::optional<uint32_t> h) {
  if (!w || !h) return std::nullopt;
  return cv::Size(side(*w), side(*h));
}

bool is_rst(unsigned char m) { return m >= 0xD0 && m <= 0xD7; }

// PNG: the 8-byte signature, then the IHDR chunk (length, "IHDR", width, height).
std::optional<cv::Size> png_size(const Bytes& f) {
  if (!f.starts(12, "IHDR")) return std::nullopt;
  return size_of(f.big(16, 4), f.big(20, 4));
}

// JPEG: the segments after SOI to the first start-of-frame (SOF0-SOF15 but DHT, JPG and
// DAC), whose payload holds precision, height, width.
std::optional<cv::Size> jpeg_size(const Bytes& f) {
  size_t pos = 2;
  while (f.has(pos, 2)) {
    const unsigned char m = f.at(pos + 1);
    if (f.at(pos) != 0xFF) return std::nullopt;
    if (m == 0xFF) {  // fill byte: the marker follows
      ++pos;
      continue;
    }
    if (m == 0xD8 || m == 0x01 || is_rst(m)) {  // no payload
      pos += 2;
      continue;
    }
    const auto length = f.big(pos + 2, 2);
    if (!length || *length < 2) return std::nullopt;
    if (m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC) {
      const auto h = f.big(pos + 5, 2), w = f.big(pos + 7, 2);
      return size_of(w, h);
    }
    pos += 2 + *length;
  }
  return std::nullopt;
}

// TIFF: the first image file directory (the image OpenCV reads), its tags 256 (ImageWidth)
// and 257 (ImageLength), each a SHORT or a LONG in the file's byte order.
std::optional<cv::Size> tiff_size(const Bytes& f) {
  const bool le = f.at(0) == 'I';
  const auto number = [&](size_t at, int n) { return le ? f.little(at, n) : f.big(at, n); };
  const auto ifd = number(4, 4);
  if (!ifd) return std::nullopt;
  const auto entries = number(*ifd, 2);
  if (!entries) return std::nullopt;
  std::optional<uint32_t> w, h;
  for (uint32_t i = 0; i < *entries; ++i) {
    const size_t e = *ifd + 2 + size_t{12} * i;
    const auto tag = number(e, 2), type = number(e + 2, 2);
    if (!tag || !type) return std::nullopt;
    if (*tag != 256 && *tag != 257) continue;
    const auto value = *type == 3 ? number(e + 8, 2) : *type == 4 ? number(e + 8, 4) : std::nullopt;
    (*tag == 256 ? w : h) = value;
  }
  return size_of(w, h);
}

// WebP: the RIFF container's first chunk, lossy (VP8: 14-bit sides after the start code),
// lossless (VP8L: 14-bit sides less one after the signature byte) or extended (VP8X: the
// canvas, 24-bit sides less one).
std::optional<cv::Size> webp_size(const Bytes& f) {
  const auto plus_one = [](std::optional<uint32_t> v) {
    return v ? std::optional<uint32_t>(*v + 1) : v;
  };
  if (f.starts(12, "VP8 ") && f.starts(23, "\x9d\x01\x2a")) {
    const auto w = f.little(26, 2), h = f.little(28, 2);
    if (!w || !h) return std::nullopt;
    return cv::Size(side(*w & 0x3fff), side(*h & 0x3fff));
  }
  if (f.starts(12, "VP8L") && f.has(20, 1) && f.at(20) == 0x2f) {
    const auto bits = f.little(21, 4);
    if (!bits) return std::nullopt;
    return cv::Size(side((*bits & 0x3fff) + 1), side(((*bits >> 14) & 0x3fff) + 1));
  }
  if (f.starts(12, "VP8X")) return size_of(plus_one(f.little(24, 3)), plus_one(f.little(27, 3)));
  return std::nullopt;
}

// BMP: the DIB header after the 14-byte file header: OS/2's 12-byte one (16-bit sides) or
// Windows' (32-bit signed sides; a negative height is a top-down image).
std::optional<cv::Size> bmp_size(const Bytes& f) {
  const auto dib = f.little(14, 4);
  if (!dib) return std::nullopt;
  if (*dib == 12) return size_of(f.little(18, 2), f.little(20, 2));
  const auto w = f.little(18, 4), h = f.little(22, 4);
  if (!w || !h || static_cast<int32_t>(*w) < 0) return std::nullopt;
  const int64_t height = static_cast<int32_t>(*h);
  return cv::Size(side(*w), side(static_cast<uint64_t>(std::llabs(height))));
}

// Sun raster: the magic number, then width and height, 32 bits big-endian.
std::optional<cv::Size> sun_raster_size(const Bytes& f) {
  return size_of(f.big(4, 4), f.big(8, 4));
}

// The text header of the Netpbm family and of Radiance HDR, as whitespace-separated words
// ('#' starts a comment to the line's end in Netpbm); the first 4096 bytes are enough.
std::vector<std::string> header_words(std::string_view text, size_t from, bool comments) {
  std::vector<std::string> words;
  std::string word;
  for (size_t i = from; i < std::min<size_t>(text.size(), 4096); ++i) {
    const char c = text[i];
    if (comments && c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    }
    if (std::isspace(static_cast<unsigned char>(c)) || (comments && c == '#')) {
      if (!word.empty()) words.push_back(std::move(word)), word.clear();
    } else {
      word.push_back(c);
    }
  }
  if (!word.empty()) words.push_back(word);
  return words;
}

std::optional<uint32_t> whole_number(const std::string& word) {
  if (word.empty() || word.size() > 10 || !std::all_of(word.begin(), word.end(), ::isdigit))
    return std::nullopt;
  return static_cast<uint32_t>(std::min<unsigned long long>(std::stoull(word), UINT32_MAX));
}

// PBM, PGM, PPM (P1-P6) and PFM (PF, Pf): the signature, then width and height in ASCII.
std::optional<cv::Size> netpbm_size(const Bytes& f) {
  const auto words = header_words(f.b, 2, true);
  if (words.size() < 2) return std::nullopt;
  return size_of(whole_number(words[0]), whole_number(words[1]));
}

// PAM (P7): "WIDTH n" and "HEIGHT n" lines before ENDHDR.
std::optional<cv::Size> pam_size(const Bytes& f) {
  const auto words = header_words(f.b, 2, true);
  std::optional<uint32_t> w, h;
  for (size_t i = 0; i + 1 < words.size() && words[i] != "ENDHDR"; ++i) {
    if (words[i] == "WIDTH") w = whole_number(words[i + 1]);
    if (words[i] == "HEIGHT") h = whole_number(words[i + 1]);
  }
  return size_of(w, h);
}

// Radiance HDR: header lines up to an empty one, then the resolution line, "-Y rows +X
// columns" (or with the axes swapped).
std::optional<cv::Size> hdr_size(const Bytes& f) {
  const size_t end = f.b.find("\n\n");
  if (end == std::string_view::npos) return std::nullopt;
  const auto words = header_words(f.b.substr(0, f.b.find('\n', end + 2)), end + 2, false);
  if (words.size() < 4 || words[0].size() != 2 || words[2].size() != 2) return std::nullopt;
  const auto first = whole_number(words[1]), second = whole_number(words[3]);
  return words[0][1] == 'Y' ? size_of(second, first) : size_of(first, second);
}

struct Format {
  const char* name;
  size_t offset;
  std::string_view signature;
  std::optional<cv::Size> (*size)(const Bytes&);  // nullptr: the size is not read
};

using namespace std::string_view_literals;

// In OpenCV's order of decoders; the signatures do not overlap.
const Format kFormats[] = {
    {"BMP", 0, "BM"sv, bmp_size},
    {"Radiance HDR", 0, "#?RADIANCE"sv, hdr_size},
    {"Radiance HDR", 0, "#?RGBE"sv, hdr_size},
    {"JPEG", 0, "\xff\xd8"sv, jpeg_size},
    {"WebP", 8, "WEBP"sv, webp_size},
    {"PNG", 0, "\x89PNG\r\n\x1a\n"sv, png_size},
    {"DICOM", 128, "DICM"sv, nullptr},
    {"Sun raster", 0, "\x59\xa6\x6a\x95"sv, sun_raster_size},
    {"JPEG 2000", 0, "\x00\x00\x00\x0cjP  \r\n\x87\n"sv, nullptr},
    {"JPEG 2000", 0, "\xff\x4f\xff\x51"sv, nullptr},
    {"OpenEXR", 0, "\x76\x2f\x31\x01"sv, nullptr},
    {"TIFF", 0, "II*\0"sv, tiff_size},
    {"TIFF", 0, "MM\0*"sv, tiff_size},
    {"BigTIFF", 0, "II+\0"sv, nullptr},
    {"BigTIFF", 0, "MM\0+"sv, nullptr},
    {"PFM", 0, "PF"sv, netpbm_size},
    {"PFM", 0, "Pf"sv, netpbm_size},
    {"PAM", 0, "P7"sv, pam_size},
};

}  // namespace

ImageHeader read_image_header(std::string_view bytes) {
  const Bytes f{bytes};
  for (const Format& format : kFormats) {
    if (!f.starts(format.offset, format.signature)) continue;
    if (format.offset == 8 && !f.starts(0, "RIFF")) continue;
    ImageHeader h{format.name, format.size != nullptr, std::nullopt};
    if (format.size) h.size = format.size(f);
    return h;
  }
  if (f.has(0, 2) && f.at(0) == 'P' && f.at(1) >= '1' && f.at(1) <= '6')
    return {"PNM", true, netpbm_size(f)};
  return {};
}

bool jpeg_is_complete(std::string_view bytes) {
  const Bytes f{bytes};
  size_t pos = 2;
  while (f.has(pos, 2)) {
    const unsigned char m = f.at(pos + 1);
    if (f.at(pos) != 0xFF) return false;
    if (m == 0xD9) return true;  // EOI
    if (m == 0xFF || m == 0xD8 || m == 0x01 || is_rst(m)) {
      pos += m == 0xFF ? 1 : 2;
      continue;
    }
    const auto length = f.big(pos + 2, 2);
    if (!length || *length < 2 || !f.has(pos + 2, *length)) return false;
    pos += 2 + *length;
    if (m != 0xDA) continue;
    // After a start-of-scan, entropy-coded data up to the next marker: in it 0xFF is followed
    // by a stuffed 0x00, a restart marker or more 0xFF fill.
    while (f.has(pos, 2)) {
      const void* ff = std::memchr(bytes.data() + pos, 0xFF, bytes.size() - pos);
      if (!ff) return false;
      pos = static_cast<size_t>(static_cast<const char*>(ff) - bytes.data());
      if (!f.has(pos, 2)) return false;
      const unsigned char next = f.at(pos + 1);
      if (next != 0x00 && next != 0xFF && !is_rst(next)) break;
      pos += next == 0xFF ? 1 : 2;
    }
  }
  return false;
}

}  // namespace shr
