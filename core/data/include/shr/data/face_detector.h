// A face detector: every face of a photo as a box, with five points where the detector gives
// them, and where its box puts the landmark box. Two live here (data links OpenCV's
// objdetect): YuNet, the default, through cv::FaceDetectorYN, and OpenCV's Haar cascade; dlib's
// HOG detector is in baselines (dlib_face_detector.h), and baselines/face_detectors.h makes any
// of them from its name.
#pragma once

#include <memory>
#include <optional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "shr/data/face_detection.h"

namespace shr {

struct FaceDetection {
  cv::Rect2f box;  // in image pixels
  // YuNet's five points: the eye on the image's left, the other eye, the nose tip, the mouth
  // corner on the image's left, the other. Empty for a detector that gives none.
  std::vector<cv::Point2f> points;
  float score = 1;
};

// The face's in-plane rotation in radians, from its eyes (0 without points): the angle of the
// line from the image-left eye to the other, positive when the other is lower (y down).
float face_roll(const FaceDetection& face);

// The detection with the largest box, or nullopt when there is none.
std::optional<FaceDetection> largest_face(const std::vector<FaceDetection>& faces);

class FaceDetector {
 public:
  virtual ~FaceDetector() = default;
  // Every face of an RGB image (CV_8UC3), best first. Thread-safe. Throws
  // std::invalid_argument for another image type.
  virtual std::vector<FaceDetection> detect(const cv::Mat& rgb) const = 0;
  // "yunet", "haar", "dlib-hog", or the model file a user gave: for provenance and tables.
  virtual std::string name() const = 0;
  // Where its box puts the landmark box (face_detection.h), measured by `shr measure-boxes
  // --split train` on ../shared/data/300w.
  virtual FaceBoxOffsets offsets() const = 0;
};

// How YuNet is run. A photo is scaled to `input_side` pixels on its larger side (never up:
// YuNet finds faces down to ~10 pixels, and a larger input only costs time), and where that
// finds nothing, run again at `second_pass_side` (small faces in big photos). Detections
// scoring below `score_threshold` are dropped; `nms_threshold` is the IoU above which the
// weaker of two boxes is suppressed. The values are measured in docs/face-detection.md.
struct YuNetSettings {
  int input_side = 640;
  int second_pass_side = 1600;
  float score_threshold = 0.6f;
  float nms_threshold = 0.3f;
};

// The shipped model: ASSETS/face_detector/face_detection_yunet_2022mar.onnx (MIT).
std::string default_yunet_model();

// Where YuNet's box puts the landmark box: the medians of `shr measure-boxes
// ../shared/data/300w/helen-train ../shared/data/300w/afw --split train --face-detector yunet`
// over the 1,018 faces (it finds all): the landmark box's side is 0.762 face box sides
// (quartiles 0.748-0.775) and its centre 0.119 sides lower (0.106-0.129).
inline constexpr FaceBoxOffsets kYuNetOffsets{0.762f, 0.119f};

// YuNet from an ONNX file. Throws std::runtime_error naming the file and what is wrong: not
// there or not a regular file, a digest that differs from the SHA256SUMS beside it (the
// shipped file has one), not ONNX, or not a YuNet detector (its outputs are not YuNet's).
std::unique_ptr<FaceDetector> yunet_face_detector(const std::string& onnx = default_yunet_model(),
                                                  YuNetSettings settings = {});

// OpenCV's Haar cascade (detect_faces): scores are 1, no points.
std::unique_ptr<FaceDetector> haar_face_detector(const std::string& cascade = default_face_cascade());

}  // namespace shr
