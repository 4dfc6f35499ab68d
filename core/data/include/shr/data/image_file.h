// Writing an image file atomically: OpenCV encodes it in memory (by the path's extension) and
// the bytes replace the file in one rename (atomic_file.h), so a killed writer never leaves a
// truncated PNG that decodes as a half-grey image.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace shr {

// Writes an RGB (or grey) image to `path` (.png, .jpg, ... by its extension); throws
// std::runtime_error "PATH: cannot write the image (...)" when the extension is unknown or the
// folder cannot be written, leaving `path` as it was.
void write_image_atomically(const std::string& path, const cv::Mat& rgb);

}  // namespace shr
