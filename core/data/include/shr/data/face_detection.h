// Finding the face in a photo (the face ROI the detector networks crop around), with the
// Viola-Jones cascades Debian ships in opencv-data, and the crop a heatmap network is given.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "shr/data/face_view.h"

namespace shr {

// OpenCV's frontal-face cascade (haarcascade_frontalface_alt2.xml) in opencv-data's folder;
// SHR_FACE_CASCADE overrides it.
std::string default_face_cascade();

// The largest face in an RGB image, or nullopt when there is none. Throws std::runtime_error
// naming the cascade file when it does not load.
std::optional<cv::Rect> detect_face(const cv::Mat& rgb, const std::string& cascade = default_face_cascade());

// Where the cascade's face box puts the landmarks (brows to chin, the box of the FPs and NFPs):
// measured on the 1,076 faces of ../shared/data/300w it finds (of 1,207), their box's side is
// 0.93 times the face box's (sd 0.10) and its centre 0.15 sides lower.
inline constexpr float kCascadeLandmarkSide = 0.93f, kCascadeLandmarkDrop = 0.15f;
cv::Rect2f landmark_box_of_face(const cv::Rect& face);

// The square the networks see, in whole image pixels: `context` times the larger side of the
// landmark box (face_view.h's square_crop: the networks were trained on such views); it may
// reach past the image, whose outside reads as black.
cv::Rect network_crop(const cv::Rect2f& landmark_box, float context = kViewContext);

// The pixels of `box` (zero where it leaves the image).
cv::Mat crop_with_border(const cv::Mat& image, const cv::Rect& box);

}  // namespace shr
