#include "shr/model/contour.h"

#include <algorithm>
#include <limits>

namespace shr {

std::array<int, kNumNFPs> march_contour(const FaceModel& model, const Eigen::Matrix3Xf& vertices,
                                        const WeakPerspective& pose) {
  // The model's x axis (to the subject's left) in camera space, without its depth component:
  // outward is -axis on the subject's right (iBUG 1-8) and +axis on the left (10-17).
  Eigen::Vector2f axis = pose.rotation.col(0).head<2>();
  if (axis.norm() < 1e-6f) axis = Eigen::Vector2f::UnitX();  // seen exactly side-on
  axis.normalize();
  std::array<int, kNumNFPs> chosen{};
  for (int i = 0; i < kNumNFPs; ++i) {
    const std::vector<int>& line = model.landmarks.nfp[i];
    const int ibug = nfp_layout()[i].ibug;
    const float side = ibug < 9 ? -1.0f : 1.0f;
    float best = -std::numeric_limits<float>::max();
    chosen[i] = line.front();
    if (line.size() == 1) continue;
    for (int id : line) {
      const float outward = side * axis.dot((pose.rotation * vertices.col(id)).head<2>());
      if (outward > best) best = outward, chosen[i] = id;
    }
  }
  return chosen;
}

void polyline_tangents(const Eigen::Ref<const Eigen::Matrix2Xf>& points,
                       Eigen::Ref<Eigen::Matrix2Xf> t) {
  const Eigen::Index n = points.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2f d =
        points.col(std::min(i + 1, n - 1)) - points.col(std::max<Eigen::Index>(i - 1, 0));
    t.col(i) = d.norm() > 1e-6f ? Eigen::Vector2f(d.normalized()) : Eigen::Vector2f::UnitX();
  }
}

Eigen::Matrix2Xf polyline_tangents(const Eigen::Matrix2Xf& points) {
  Eigen::Matrix2Xf t(2, points.cols());
  polyline_tangents(points, t);
  return t;
}

void nfp_tangents(const Eigen::Ref<const Eigen::Matrix2Xf>& nfps, Eigen::Ref<Eigen::Matrix2Xf> t) {
  constexpr int kContour = 17, kRidge = kNumNFPs - kContour;
  polyline_tangents(nfps.leftCols(kContour), t.leftCols(kContour));
  polyline_tangents(nfps.rightCols(kRidge), t.rightCols(kRidge));
}

Eigen::Matrix2Xf nfp_tangents(const Eigen::Matrix2Xf& nfps) {
  Eigen::Matrix2Xf t(2, kNumNFPs);
  nfp_tangents(nfps, t);
  return t;
}

}  // namespace shr
