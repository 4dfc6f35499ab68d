#include "shr/baselines/face_detectors.h"

#include <stdexcept>

#include "shr/baselines/dlib_face_detector.h"

namespace shr {

namespace {

class DlibHogFaceDetector : public FaceDetector {
 public:
  std::vector<FaceDetection> detect(const cv::Mat& rgb) const override {
    std::vector<FaceDetection> faces;
    for (const cv::Rect2f& r : detect_dlib_faces(rgb)) faces.push_back({r, {}, 1.0f});
    return faces;
  }
  std::string name() const override { return "dlib-hog"; }
  FaceBoxOffsets offsets() const override { return kDlibOffsets; }
};

bool is_onnx(const std::string& name) {
  return name.size() > 5 && name.compare(name.size() - 5, 5, ".onnx") == 0;
}

}  // namespace

bool is_face_detector_name(const std::string& name) {
  return name == "yunet" || name == "haar" || name == "dlib-hog" || is_onnx(name);
}

std::unique_ptr<FaceDetector> dlib_hog_face_detector() {
  detect_dlib_faces(cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(0)));  // a build without dlib says so now
  return std::make_unique<DlibHogFaceDetector>();
}

std::unique_ptr<FaceDetector> make_face_detector(const std::string& name, const std::string& cascade,
                                                 YuNetSettings yunet) {
  if (name == "yunet") return yunet_face_detector(default_yunet_model(), yunet);
  if (name == "haar") return haar_face_detector(cascade);
  if (name == "dlib-hog") return dlib_hog_face_detector();
  if (is_onnx(name)) return yunet_face_detector(name, yunet);
  throw std::runtime_error("--face-detector " + name + ": not " + kFaceDetectorChoices);
}

}  // namespace shr
