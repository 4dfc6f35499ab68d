// Finding the face in a photo (the face ROI the detector networks crop around), with the
// Viola-Jones cascades Debian ships in opencv-data, and the crop a heatmap network is given.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace shr {

// OpenCV's frontal-face cascade (haarcascade_frontalface_alt2.xml) in opencv-data's folder;
// SHR_FACE_CASCADE overrides it.
std::string default_face_cascade();

// The largest face in an RGB image, or nullopt when there is none. Throws std::runtime_error
// naming the cascade file when it does not load.
std::optional<cv::Rect> detect_face(const cv::Mat& rgb, const std::string& cascade = default_face_cascade());

// The square the networks see: centred on the face box, `context` times its larger side (the
// cascade's box is tight, heatmap networks want the brow and the chin inside), in image pixels;
// it may reach past the image, whose outside reads as black.
cv::Rect face_crop_box(const cv::Rect& face, float context = 1.4f);

// The pixels of `box` (zero where it leaves the image).
cv::Mat crop_with_border(const cv::Mat& image, const cv::Rect& box);

}  // namespace shr
