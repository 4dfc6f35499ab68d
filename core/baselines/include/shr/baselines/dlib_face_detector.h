// dlib's HOG frontal face detector (get_frontal_face_detector, Dalal-Triggs features with a
// linear SVM): the detector whose boxes dlib's 68-point predictor was trained from, so the
// box to give that predictor. Lives in shr_dlib with it.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "shr/data/face_detection.h"

namespace shr {

// Image doublings before detecting, as dlib's own examples run it (face_detector.py's
// `detector(img, 1)`, face_landmark_detection_ex's pyramid_up): faces down to 40 pixels.
inline constexpr int kDlibUpsample = 1;

// Every face dlib's detector finds in an RGB image, in image pixels (left, top, right - left,
// bottom - top of dlib's rectangles, the box DlibShapePredictor::predict turns back into the
// same rectangle). Thread-safe.
std::vector<cv::Rect2f> detect_dlib_faces(const cv::Mat& rgb, int upsample = kDlibUpsample);

// Where dlib's face box puts the landmark box (face_detection.h's FaceBoxOffsets): measured
// by `shr measure-boxes ../shared/data/300w/helen-train ../shared/data/300w/afw --split train`
// on the 974 of those 1,018 faces dlib finds (upsampled once), the medians: the landmark box's
// side is 0.995 face box sides and its centre 0.108 sides lower.
inline constexpr float kDlibLandmarkSide = 0.995f, kDlibLandmarkDrop = 0.108f;
inline constexpr FaceBoxOffsets kDlibOffsets{kDlibLandmarkSide, kDlibLandmarkDrop};

// dlib's box for an annotated face, the box to give its predictor: its detector's face that
// matches the true landmark box (matching_face), or nullopt where it finds none.
std::optional<cv::Rect2f> dlib_face_of_annotation(const cv::Mat& rgb, const cv::Rect2f& true_landmark_box);

}  // namespace shr
