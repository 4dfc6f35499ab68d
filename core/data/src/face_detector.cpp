#include "shr/data/face_detector.h"

#include <algorithm>
#include <cmath>

namespace shr {

float face_roll(const FaceDetection& face) {
  if (face.points.size() < 2) return 0;
  const cv::Point2f d = face.points[1] - face.points[0];
  return std::atan2(d.y, d.x);
}

std::optional<FaceDetection> largest_face(const std::vector<FaceDetection>& faces) {
  if (faces.empty()) return std::nullopt;
  return *std::max_element(faces.begin(), faces.end(), [](const FaceDetection& a, const FaceDetection& b) {
    return a.box.area() < b.box.area();
  });
}

namespace {

class HaarFaceDetector : public FaceDetector {
 public:
  explicit HaarFaceDetector(std::string cascade) : cascade_(std::move(cascade)) {
    detect(cv::Mat(32, 32, CV_8UC3, cv::Scalar::all(0)));  // loads it: a bad file fails here
  }
  std::vector<FaceDetection> detect(const cv::Mat& rgb) const override {
    std::vector<FaceDetection> faces;
    for (const cv::Rect& r : detect_faces(rgb, cascade_)) faces.push_back({cv::Rect2f(r), {}, 1.0f});
    return faces;
  }
  std::string name() const override { return "haar"; }
  FaceBoxOffsets offsets() const override { return kCascadeOffsets; }

 private:
  std::string cascade_;
};

}  // namespace

std::unique_ptr<FaceDetector> haar_face_detector(const std::string& cascade) {
  return std::make_unique<HaarFaceDetector>(cascade);
}

}  // namespace shr
