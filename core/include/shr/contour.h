// Pose-dependent contour NFPs by landmark marching (Zhu et al., "Face Alignment Across
// Large Poses", the paper's reference [41/42]): on each contour NFP's candidate vertex line,
// the silhouette point is the vertex farthest outwards for the current rotation.
#pragma once

#include <Eigen/Core>
#include <array>

#include "shr/face_model.h"
#include "shr/weak_perspective.h"

namespace shr {

// The vertex chosen for each of the 21 NFPs of `model` under `pose` (nose ridge and chin
// keep their single vertex). "Outwards" is along the face's own left-right axis as seen in
// the image, so the choice does not change with in-plane roll.
std::array<int, kNumNFPs> march_contour(const FaceModel& model, const Eigen::Matrix3Xf& vertices,
                                        const WeakPerspective& pose);

}  // namespace shr
