// Y_2D: a model shape projected into the image by a pose, with its FPs and NFPs (contour
// NFPs marched for the pose) and, given a depth buffer, which of them the face hides.
#pragma once

#include <Eigen/Core>
#include <array>

#include "shr/model/face_model.h"
#include "shr/model/software_renderer.h"
#include "shr/model/weak_perspective.h"

namespace shr {

struct ProjectedModel {
  Eigen::Matrix2Xf vertices;  // 2 x N image points
  Eigen::Matrix2Xf fps;       // 2 x 19 (P · y_a)
  Eigen::Matrix2Xf nfps;      // 2 x 21 (P · y_b)
  std::array<int, kNumNFPs> nfp_vertex{};
  std::array<bool, kNumFPs> fp_self_occluded{};
  std::array<bool, kNumNFPs> nfp_self_occluded{};
};

// Depth tolerance for self-occlusion, in millimetres: FPs such as the eye centres are means
// of surface vertices and lie slightly below the surface.
inline constexpr float kSelfOcclusionToleranceMm = 3.0f;

// Projects `vertices` (a shape of `model`); with `render` (the same shape and pose rendered)
// landmarks behind the surface are marked self-occluded, otherwise none are.
ProjectedModel project_model(const FaceModel& model, const Eigen::Matrix3Xf& vertices,
                             const WeakPerspective& pose, const RenderedFace* render = nullptr);

}  // namespace shr
