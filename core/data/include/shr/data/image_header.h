// What an image file's first bytes say, read before OpenCV decodes it: the format, from its
// signature (never from the file's extension, which OpenCV ignores too), and the width and
// height its header declares. The formats whose header is read are the ones OpenCV 4.6
// decodes here but for OpenEXR, JPEG 2000, DICOM and BigTIFF, which are refused: decoding an
// image whose size is unknown could allocate any amount.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace shr {

struct ImageHeader {
  // "PNG", "JPEG", "TIFF", ...; empty when the bytes start with no known signature.
  std::string format;
  // Whether this build reads the format's size (and so decodes it).
  bool read = false;
  // nullopt when the header is cut short or malformed.
  std::optional<cv::Size> size;
};

ImageHeader read_image_header(std::string_view bytes);

// Whether a JPEG's segments and entropy-coded data run to its end-of-image marker. libjpeg
// decodes a JPEG cut short with a grey lower part and only a warning on stderr.
bool jpeg_is_complete(std::string_view bytes);

}  // namespace shr
