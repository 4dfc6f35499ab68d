#include "shr/data/face_detection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <stdexcept>
#include <vector>

#include "shr/common/limits.h"

namespace shr {

std::string default_face_cascade() {
  if (const char* env = std::getenv("SHR_FACE_CASCADE"); env && *env) return env;
  return "/usr/share/opencv4/haarcascades/haarcascade_frontalface_alt2.xml";
}

namespace {

// The cascade of a file, loaded once per thread (about 12 ms a load; a classifier is not to be
// shared between threads while it detects).
cv::CascadeClassifier& cascade_classifier(const std::string& cascade) {
  thread_local std::map<std::string, cv::CascadeClassifier> loaded;
  if (const auto it = loaded.find(cascade); it != loaded.end()) return it->second;
  cv::CascadeClassifier classifier;
  if (!std::filesystem::exists(cascade) || !classifier.load(cascade)) {
    throw std::runtime_error(cascade +
                             ": cannot load the face cascade (Debian's opencv-data package has "
                             "it; or give the face box yourself)");
  }
  return loaded.emplace(cascade, std::move(classifier)).first->second;
}

}  // namespace

std::vector<cv::Rect> detect_faces(const cv::Mat& rgb, const std::string& cascade) {
  if (rgb.empty() || rgb.type() != CV_8UC3)
    throw std::invalid_argument("face detection takes an RGB image (8 bits, 3 channels)");
  cv::CascadeClassifier& classifier = cascade_classifier(cascade);
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::equalizeHist(grey, grey);
  std::vector<cv::Rect> faces;
  const int smallest = std::max(24, std::min(rgb.cols, rgb.rows) / 10);
  classifier.detectMultiScale(grey, faces, 1.1, 4, 0, cv::Size(smallest, smallest));
  return faces;
}

namespace {

cv::Rect2f square(float cx, float cy, float side) { return {cx - 0.5f * side, cy - 0.5f * side, side, side}; }
float face_side(const cv::Rect2f& face) { return std::max(face.width, face.height); }
float landmark_side(const cv::Rect2f& box) { return std::sqrt(box.width * box.height); }
cv::Point2f centre(const cv::Rect2f& box) { return {box.x + 0.5f * box.width, box.y + 0.5f * box.height}; }

float median(std::vector<float> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

cv::Rect2f landmark_box_of_face(const cv::Rect2f& face, FaceBoxOffsets o) {
  const float s = face_side(face);
  const cv::Point2f c = centre(face);
  return square(c.x, c.y + o.drop * s, o.side * s);
}

cv::Rect2f face_box_of_landmarks(const cv::Rect2f& landmark_box, FaceBoxOffsets o) {
  const float s = landmark_side(landmark_box) / o.side;
  const cv::Point2f c = centre(landmark_box);
  return square(c.x, c.y - o.drop * s, s);
}

FaceBoxOffsets measure_face_box_offsets(const std::vector<std::pair<cv::Rect2f, cv::Rect2f>>& pairs) {
  if (pairs.empty()) throw std::invalid_argument("no faces to measure the face box offsets on");
  std::vector<float> sides, drops;
  for (const auto& [face, landmarks] : pairs) {
    const float s = face_side(face);
    sides.push_back(landmark_side(landmarks) / s);
    drops.push_back((centre(landmarks).y - centre(face).y) / s);
  }
  return {median(sides), median(drops)};
}

float box_iou(const cv::Rect2f& a, const cv::Rect2f& b) {
  const float both = (a & b).area(), either = a.area() + b.area() - both;
  return either > 0 ? both / either : 0.0f;
}

bool box_finds_face(const cv::Rect2f& face, const cv::Rect2f& truth) {
  const float ratio = face_side(face) / landmark_side(truth);
  return truth.contains(centre(face)) && ratio >= 0.5f && ratio <= 2.5f;
}

std::optional<cv::Rect2f> matching_face(const std::vector<cv::Rect2f>& faces, FaceBoxOffsets o,
                                        const cv::Rect2f& truth) {
  std::optional<cv::Rect2f> best;
  float best_iou = kMatchingIou;
  for (const cv::Rect2f& f : faces) {
    const float iou = box_iou(landmark_box_of_face(f, o), truth);
    if (iou >= best_iou) best = f, best_iou = iou;
  }
  return best;
}

void check_landmark_box(const cv::Rect2f& b, float context, const std::string& what) {
  const auto bad = [&](const std::string& why) {
    char box[128];
    std::snprintf(box, sizeof box, " (%g %g %g %g) ", b.x, b.y, b.width, b.height);
    throw std::runtime_error(what + box + why);
  };
  if (!(std::isfinite(b.x) && std::isfinite(b.y) && b.width > 0 && b.height > 0 &&
        std::isfinite(b.width) && std::isfinite(b.height)))
    bad("must be finite with a positive width and height");
  if (std::abs(b.x) > limits::kMaxCoordinate || std::abs(b.y) > limits::kMaxCoordinate)
    bad("lies outside +-" + std::to_string(static_cast<int>(limits::kMaxCoordinate)) + " pixels");
  if (!(context * std::max(b.width, b.height) <= limits::kMaxImageSide))
    bad("is too large: its crop would be more than " + std::to_string(limits::kMaxImageSide) +
        " pixels a side");
}

cv::Rect network_crop(const cv::Rect2f& landmark_box, float context) {
  check_landmark_box(landmark_box, context, "the landmark box");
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
