// Image files, read and written. Reading a photo or a sample's image: the file must be a
// regular one within limits::kMaxImageFileBytes (input_file.h), its format is told from its
// signature and its size read from its header (image_header.h) and checked against
// limits::kMaxImageSide and kMaxImagePixels before anything is decoded, so that a header
// claiming 60000x60000 gets a line naming the file instead of a 10 GB allocation or OpenCV's
// raw assertion; a format whose size is not read is refused, and so is a JPEG cut short. Writing one:
// OpenCV encodes it in memory (by the path's extension) and the bytes replace the file in one
// rename (atomic_file.h), so a killed writer never leaves a truncated PNG that decodes as a
// half-grey image.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace shr {

// The width and height the image's header declares; nullopt for a file that cannot be
// opened, a format whose size is not read and a header too short or malformed to say.
std::optional<cv::Size> image_header_size(const std::string& path);

// Throws std::runtime_error "PATH: the image is WxH pixels; ..." when its header declares
// more than the caps; "PATH: not a regular file (a FIFO)", "PATH: the image is OpenEXR, ...",
// "PATH: the JPEG is cut short ..." and the like. Nothing for a file that cannot be opened or
// starts with no image signature: read_rgb_image gives no image for it.
void check_image_size(const std::string& path);

// The image as 8-bit RGB, checked by check_image_size first; an empty Mat when it is missing,
// not an image or corrupt past its header.
cv::Mat read_rgb_image(const std::string& path);

// Writes an RGB (or grey) image to `path` (.png, .jpg, ... by its extension); throws
// std::runtime_error "PATH: cannot write the image (...)" when the extension is unknown or the
// folder cannot be written, leaving `path` as it was.
void write_image_atomically(const std::string& path, const cv::Mat& rgb);

}  // namespace shr
