#include "shr/data/image_file.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "shr/common/atomic_file.h"
#include "shr/common/input_file.h"
#include "shr/common/limits.h"
#include "shr/data/image_header.h"

namespace shr {

namespace {

constexpr char kReadFormats[] =
    "PNG, JPEG, TIFF, WebP, BMP, PNM, PAM, PFM, Sun raster and Radiance HDR";

void refuse(const std::string& path, const std::string& why) {
  throw std::runtime_error(path + ": " + why);
}

// The file's bytes once its header says a size within the caps (and a JPEG is whole); nullopt
// when it cannot be opened or starts with no image signature.
std::optional<std::string> checked_image_bytes(const std::string& path) {
  std::optional<std::string> bytes =
      read_input_file(path, limits::kMaxImageFileBytes, "an image file");
  if (!bytes) return std::nullopt;
  const ImageHeader header = read_image_header(*bytes);
  if (header.format.empty()) return std::nullopt;
  if (!header.read)
    refuse(path, "the image is " + header.format +
                     ", whose size is not read before decoding: this build reads " + kReadFormats +
                     " (convert it to PNG)");
  if (!header.size)
    refuse(path,
           "the " + header.format + " header does not say the image's size (cut short or corrupt)");
  const cv::Size size = *header.size;
  if (size.width > limits::kMaxImageSide || size.height > limits::kMaxImageSide ||
      static_cast<long long>(size.width) * size.height > limits::kMaxImagePixels) {
    refuse(path, "the image is " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                     " pixels; at most " + std::to_string(limits::kMaxImageSide) + " a side and " +
                     std::to_string(limits::kMaxImagePixels) + " in all are read");
  }
  // Refused, not decoded with a warning: libjpeg fills the missing part with grey and says so
  // only on stderr, and registering such a photo would give landmarks on grey.
  if (header.format == "JPEG" && !jpeg_is_complete(*bytes))
    refuse(path, "the JPEG is cut short (it ends before its end-of-image marker)");
  return bytes;
}

}  // namespace

std::optional<cv::Size> image_header_size(const std::string& path) {
  const std::optional<std::string> bytes =
      read_input_file(path, limits::kMaxImageFileBytes, "an image file");
  return bytes ? read_image_header(*bytes).size : std::nullopt;
}

void check_image_size(const std::string& path) { checked_image_bytes(path); }

cv::Mat read_rgb_image(const std::string& path) {
  const std::optional<std::string> bytes = checked_image_bytes(path);
  if (!bytes) return {};
  cv::Mat bgr;
  try {
    const cv::Mat buffer(1, static_cast<int>(bytes->size()), CV_8U,
                         const_cast<char*>(bytes->data()));
    bgr = cv::imdecode(buffer, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    return {};  // a corrupt file past its header
  }
  cv::Mat rgb;
  if (!bgr.empty()) cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

void write_image_atomically(const std::string& path, const cv::Mat& rgb) {
  cv::Mat bgr;  // a new buffer: converting into a copy of `rgb`'s header would swap its pixels
  if (rgb.channels() == 3)
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  else
    bgr = rgb;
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
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  });
}

}  // namespace shr
