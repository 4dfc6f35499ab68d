// Pose-dependent contour NFPs by landmark marching (Zhu et al., "Face Alignment Across
// Large Poses", the paper's reference [41/42]): on each contour NFP's candidate vertex line,
// the silhouette point is the vertex farthest outwards for the current rotation.
#pragma once

#include <Eigen/Core>
#include <array>

#include "shr/model/face_model.h"
#include "shr/model/weak_perspective.h"

namespace shr {

// The vertex chosen for each of the 21 NFPs of `model` under `pose` (nose ridge and chin
// keep their single vertex). "Outwards" is along the face's own left-right axis as seen in
// the image, so the choice does not change with in-plane roll.
std::array<int, kNumNFPs> march_contour(const FaceModel& model, const Eigen::Matrix3Xf& vertices,
                                        const WeakPerspective& pose);

// Unit tangents of an ordered polyline (central differences, one-sided at the ends), into
// `tangents` (sized as `points`).
void polyline_tangents(const Eigen::Ref<const Eigen::Matrix2Xf>& points,
                       Eigen::Ref<Eigen::Matrix2Xf> tangents);
Eigen::Matrix2Xf polyline_tangents(const Eigen::Matrix2Xf& points);

// Unit tangents of the 21 NFPs (2 x 21, any frame): the facial contour (NFPs 0-16, Θ1) and
// the nose ridge (17-20, Θ2) are two separate polylines. The first form allocates nothing
// (τ takes them at every move).
void nfp_tangents(const Eigen::Ref<const Eigen::Matrix2Xf>& nfps, Eigen::Ref<Eigen::Matrix2Xf> tangents);
Eigen::Matrix2Xf nfp_tangents(const Eigen::Matrix2Xf& nfps);

}  // namespace shr
