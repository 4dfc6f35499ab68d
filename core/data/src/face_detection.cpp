#include "shr/data/face_detection.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <stdexcept>
#include <vector>

namespace shr {

std::string default_face_cascade() {
  if (const char* env = std::getenv("SHR_FACE_CASCADE"); env && *env) return env;
  return "/usr/share/opencv4/haarcascades/haarcascade_frontalface_alt2.xml";
}

std::optional<cv::Rect> detect_face(const cv::Mat& rgb, const std::string& cascade) {
  if (rgb.empty() || rgb.type() != CV_8UC3)
    throw std::invalid_argument("face detection takes an RGB image (8 bits, 3 channels)");
  cv::CascadeClassifier classifier;
  if (!std::filesystem::exists(cascade) || !classifier.load(cascade)) {
    throw std::runtime_error(cascade +
                             ": cannot load the face cascade (Debian's opencv-data package has "
                             "it; or give the face box yourself)");
  }
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::equalizeHist(grey, grey);
  std::vector<cv::Rect> faces;
  const int smallest = std::max(24, std::min(rgb.cols, rgb.rows) / 10);
  classifier.detectMultiScale(grey, faces, 1.1, 4, 0, cv::Size(smallest, smallest));
  if (faces.empty()) return std::nullopt;
  return *std::max_element(faces.begin(), faces.end(),
                           [](const cv::Rect& a, const cv::Rect& b) { return a.area() < b.area(); });
}

cv::Rect2f landmark_box_of_face(const cv::Rect& face) {
  const float s = static_cast<float>(std::max(face.width, face.height));
  const float side = kCascadeLandmarkSide * s;
  const float cx = face.x + 0.5f * face.width, cy = face.y + 0.5f * face.height + kCascadeLandmarkDrop * s;
  return {cx - 0.5f * side, cy - 0.5f * side, side, side};
}

cv::Rect network_crop(const cv::Rect2f& landmark_box, float context) {
  const cv::Rect2f c = square_crop(landmark_box, context);
  const int side = std::max(1, static_cast<int>(std::lround(c.width)));
  return {static_cast<int>(std::lround(c.x)), static_cast<int>(std::lround(c.y)), side, side};
}

cv::Mat crop_with_border(const cv::Mat& image, const cv::Rect& box) {
  cv::Mat out = cv::Mat::zeros(box.size(), image.type());
  const cv::Rect inside = box & cv::Rect(0, 0, image.cols, image.rows);
  if (!inside.empty()) image(inside).copyTo(out(inside - box.tl()));
  return out;
}

}  // namespace shr
