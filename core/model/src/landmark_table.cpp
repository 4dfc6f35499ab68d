// Mapping the FP-19 / NFP-21 layouts onto a model from its 68 iBUG vertex ids.
//
// Contour candidate lines (for landmark marching, contour.h). A contour NFP is the face's
// silhouette at one height, and the silhouette moves with the pose, so a contour NFP where
// the frontal contour runs steeply (more vertical than horizontal: the cheeks) gets a
// horizontal line of candidate vertices at its height, ordered from inside the face out:
//   - vertices within +-kSlab of the face height of its iBUG vertex, on its side,
//   - from half its distance to the vertical midline (the far-side silhouette of a turned
//     face runs over the cheek) outwards,
//   - no deeper than the model's jaw line at that height when the sidecar gives one (the
//     profile silhouette lies on the mandible; behind it are the ears and the neck), else no
//     deeper than the iBUG vertex itself.
// Where the contour runs flat (around the chin) a horizontal line would slide the point
// along the contour itself, so those NFPs, and the chin, keep their own vertex.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "shr/model/face_model.h"

namespace shr {

namespace {

constexpr float kSlab = 0.04f;         // half-height of a line, as a fraction of the face
constexpr float kDepthMargin = 0.02f;  // how far behind the limit a candidate may be, likewise

int nearest_in_height(const Eigen::Matrix3Xf& vertices, const std::vector<int>& line, float y) {
  int best = -1;
  float best_d = std::numeric_limits<float>::max();
  for (int id : line) {
    const float d = std::abs(vertices(1, id) - y);
    if (d < best_d) best_d = d, best = id;
  }
  return best;
}

// contour: the 17 iBUG contour vertex ids; i: which one.
std::vector<int> candidate_line(const Eigen::Matrix3Xf& vertices, const std::vector<int>& contour,
                                int i, const std::vector<int>& jaw, float face_height) {
  const int v = contour[i];
  const Eigen::Vector2f tangent = vertices.col(contour[std::min(i + 1, 16)]).head<2>() -
                                  vertices.col(contour[std::max(i - 1, 0)]).head<2>();
  if (std::abs(tangent.y()) < std::abs(tangent.x())) return {v};
  const Eigen::Vector3f f = vertices.col(v);
  float z_min = f.z();
  if (const int back = nearest_in_height(vertices, jaw, f.y()); back >= 0) {
    z_min = std::min(z_min, vertices(2, back));
  }
  z_min -= kDepthMargin * face_height;
  std::vector<std::pair<float, int>> line{{std::abs(f.x()), v}};
  for (Eigen::Index u = 0; u < vertices.cols(); ++u) {
    const Eigen::Vector3f p = vertices.col(u);
    if (u != v && std::abs(p.y() - f.y()) <= kSlab * face_height && p.x() * f.x() > 0 &&
        std::abs(p.x()) >= 0.5f * std::abs(f.x()) && p.z() >= z_min) {
      line.emplace_back(std::abs(p.x()), static_cast<int>(u));
    }
  }
  std::sort(line.begin(), line.end());
  std::vector<int> ids;
  for (const auto& [x, id] : line) ids.push_back(id);
  return ids;
}

}  // namespace

LandmarkTable make_landmark_table(const std::vector<int>& ibug68, const Eigen::Matrix3Xf& mean,
                                  const std::vector<int>& jaw_right,
                                  const std::vector<int>& jaw_left) {
  if (ibug68.size() != kNumIbug) {
    throw std::invalid_argument("landmark table: " + std::to_string(ibug68.size()) +
                                " iBUG ids given, expected 68");
  }
  const int n = static_cast<int>(mean.cols());
  for (const auto* ids : {&ibug68, &jaw_right, &jaw_left}) {
    for (int id : *ids) {
      if (id < 0 || id >= n) {
        throw std::invalid_argument("landmark table: vertex " + std::to_string(id) +
                                    " is outside [0, " + std::to_string(n) + ")");
      }
    }
  }
  LandmarkTable table;
  table.ibug68 = ibug68;
  for (int i = 0; i < kNumFPs; ++i) {
    for (int one_based : fp_layout()[i].ibug) table.fp[i].push_back(ibug68[one_based - 1]);
  }
  const std::vector<int> contour(ibug68.begin(), ibug68.begin() + 17);
  float y_lo = std::numeric_limits<float>::max(), y_hi = -y_lo;
  for (int id : ibug68) y_lo = std::min(y_lo, mean(1, id)), y_hi = std::max(y_hi, mean(1, id));
  const float face_height = y_hi - y_lo;
  for (int i = 0; i < kNumNFPs; ++i) {
    const NfpDefinition& d = nfp_layout()[i];
    // iBUG 1-8 are on the subject's right, 10-17 on the left, 9 is the chin.
    if (d.kind == NfpKind::Contour && d.ibug != 9) {
      table.nfp[i] =
          candidate_line(mean, contour, d.ibug - 1, d.ibug < 9 ? jaw_right : jaw_left, face_height);
    } else {
      table.nfp[i] = {ibug68[d.ibug - 1]};
    }
  }
  return table;
}

}  // namespace shr
