#include "shr/data/sample.h"

#include <nlohmann/json.hpp>

namespace shr {

std::string maps_provenance(const Sample& sample, const std::string& key) {
  const nlohmann::json p = nlohmann::json::parse(sample.provenance, nullptr, false);
  if (!p.is_object() || !p.contains("maps") || !p["maps"].is_object()) return {};
  const auto v = p["maps"].find(key);
  return v != p["maps"].end() && v->is_string() ? v->get<std::string>() : std::string();
}

cv::Rect2f face_box(const Sample& sample) {
  const nlohmann::json p = nlohmann::json::parse(sample.provenance, nullptr, false);
  const auto box = p.is_object() ? p.find("landmark_box") : p.end();
  if (p.is_object() && box != p.end() && box->is_array() && box->size() == 4) {
    float v[4];
    for (int i = 0; i < 4; ++i) {
      if (!(*box)[i].is_number()) return sample.roi;
      v[i] = (*box)[i].get<float>();
    }
    if (v[2] > 0 && v[3] > 0) return {v[0], v[1], v[2], v[3]};
  }
  return sample.roi;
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
