#include "shr/ui/wireframe.h"

#include <Eigen/Geometry>
#include <map>
#include <utility>

namespace shr::ui {

float front_winding(const Eigen::Matrix3Xf& v, const Eigen::Matrix3Xi& triangles) {
  double z = 0;
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    const Eigen::Vector3f a = v.col(triangles(0, t)), b = v.col(triangles(1, t)),
                          c = v.col(triangles(2, t));
    z += (b - a).cross(c - a).z();
  }
  return z >= 0 ? 1.0f : -1.0f;
}

Wireframe::Wireframe(const Eigen::Matrix3Xi& triangles, float front_winding)
    : triangles_(triangles), winding_(front_winding) {
  std::map<std::pair<int, int>, int> index;  // edge -> its place in edges_
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(k, t), b = triangles((k + 1) % 3, t);
      const auto [at, added] = index.emplace(std::minmax(a, b), static_cast<int>(edges_.size()));
      if (added) {
        edges_.push_back({at->first.first, at->first.second});
        faces_.push_back({static_cast<int>(t), -1});
      } else {
        faces_[static_cast<size_t>(at->second)][1] = static_cast<int>(t);
      }
    }
  }
}

std::vector<uint32_t> Wireframe::visible_edges(const Eigen::Matrix2Xf& p) const {
  // Image y points down, model y up: a front face winds the other way round in the image.
  std::vector<bool> front(static_cast<size_t>(triangles_.cols()));
  for (Eigen::Index t = 0; t < triangles_.cols(); ++t) {
    const Eigen::Vector2f a = p.col(triangles_(0, t)), b = p.col(triangles_(1, t)),
                          c = p.col(triangles_(2, t));
    const float area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    front[static_cast<size_t>(t)] = -winding_ * area > 0;
  }
  std::vector<uint32_t> indices;
  indices.reserve(2 * edges_.size());
  for (size_t e = 0; e < edges_.size(); ++e) {
    const auto [f, g] = faces_[e];
    if (front[static_cast<size_t>(f)] || (g >= 0 && front[static_cast<size_t>(g)])) {
      indices.push_back(static_cast<uint32_t>(edges_[e][0]));
      indices.push_back(static_cast<uint32_t>(edges_[e][1]));
    }
  }
  return indices;
}

}  // namespace shr::ui
