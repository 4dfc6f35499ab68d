#include "shr/contour.h"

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

}  // namespace shr
