// Every face detector by the name a user gives it (--face-detector): "yunet" (the default,
// the shipped YuNet), "haar" (OpenCV's cascade), "dlib-hog" (dlib's HOG detector, upsampled
// as dlib's examples run it), or a YuNet ONNX file of one's own.
#pragma once

#include <memory>
#include <string>

#include "shr/data/face_detector.h"

namespace shr {

inline constexpr const char* kDefaultFaceDetector = "yunet";
inline constexpr const char* kFaceDetectorChoices = "a face detector (yunet, haar, dlib-hog, or a YuNet FILE.onnx)";

// Whether `name` names a face detector make_face_detector makes (a file is not opened yet).
bool is_face_detector_name(const std::string& name);

// `cascade`: the Haar cascade file "haar" loads; `yunet`: how YuNet runs. Throws std::runtime_error naming the
// detector or file and what is wrong (an unknown name lists the choices).
std::unique_ptr<FaceDetector> make_face_detector(const std::string& name,
                                                 const std::string& cascade = default_face_cascade(),
                                                 YuNetSettings yunet = {});

// dlib's HOG detector as a FaceDetector (kDlibOffsets; scores 1, no points).
std::unique_ptr<FaceDetector> dlib_hog_face_detector();

}  // namespace shr
