#include "shr/data/sample.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "shr/common/json_file.h"

namespace shr {

std::string maps_provenance(const Sample& sample, const std::string& key) {
  const nlohmann::json p = nlohmann::json::parse(sample.provenance, nullptr, false);
  if (!p.is_object() || !p.contains("maps") || !p["maps"].is_object()) return {};
  const auto v = p["maps"].find(key);
  return v != p["maps"].end() && v->is_string() ? v->get<std::string>() : std::string();
}

namespace {

// A box of the provenance; nullopt where it is not one. Through the JSON reader's checks: a
// 1e39 is out of float's range, not an inf box.
std::optional<cv::Rect2f> recorded_box(const nlohmann::json& box) {
  try {
    const std::vector<float> v = JsonValue(box, "provenance").reals(4);
    if (v[2] > 0 && v[3] > 0) return cv::Rect2f(v[0], v[1], v[2], v[3]);
  } catch (const std::runtime_error&) {
  }
  return std::nullopt;
}

}  // namespace

cv::Rect2f face_box(const Sample& sample) {
  const nlohmann::json p = nlohmann::json::parse(sample.provenance, nullptr, false);
  const auto box = p.is_object() ? p.find("landmark_box") : p.end();
  if (box == p.end()) return sample.roi;
  return recorded_box(*box).value_or(sample.roi);  // a provenance is a record, not an input
}

std::vector<cv::Rect2f> detected_landmark_boxes(const Sample& sample) {
  const nlohmann::json p = nlohmann::json::parse(sample.provenance, nullptr, false);
  std::vector<cv::Rect2f> boxes;
  if (!p.is_object() || !p.contains("faces") || !p["faces"].is_array()) return boxes;
  for (const nlohmann::json& f : p["faces"])
    if (f.is_object() && f.contains("landmark_box"))
      if (const auto box = recorded_box(f["landmark_box"])) boxes.push_back(*box);
  return boxes;
}

std::optional<cv::Rect2f> other_detected_face_at(const Sample& sample, const cv::Point2f& at) {
  const cv::Rect2f shown = face_box(sample);
  std::optional<cv::Rect2f> best;
  for (const cv::Rect2f& b : detected_landmark_boxes(sample)) {
    const float both = (b & shown).area(), iou = both / (b.area() + shown.area() - both);
    if (b.contains(at) && iou < 0.5f && (!best || b.area() < best->area())) best = b;
  }
  return best;
}

std::string box_from(const Sample& sample) {
  const nlohmann::json p = nlohmann::json::parse(sample.provenance, nullptr, false);
  return p.is_object() ? p.value("box_from", "") : "";
}

cv::Rect2f bounding_box(const Eigen::Matrix2Xf& points) {
  if (points.cols() == 0) return {};
  const Eigen::Vector2f lo = points.rowwise().minCoeff(), hi = points.rowwise().maxCoeff();
  return {lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y()};
}

cv::Rect2f landmark_roi(const Eigen::Matrix2Xf& fps, const Eigen::Matrix2Xf& nfps) {
  Eigen::Matrix2Xf all(2, fps.cols() + nfps.cols());
  all << fps, nfps;
  return bounding_box(all);
}

}  // namespace shr
