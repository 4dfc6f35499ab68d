#include "shr/model/projected_model.h"

#include "shr/model/contour.h"

namespace shr {

ProjectedModel project_model(const FaceModel& model, const Eigen::Matrix3Xf& vertices,
                             const WeakPerspective& pose, const RenderedFace* render) {
  ProjectedModel out;
  out.vertices = pose.project(vertices);
  const Eigen::Matrix3Xf fp3 = model.fp_points(vertices);
  out.fps = pose.project(fp3);
  out.nfp_vertex = march_contour(model, vertices, pose);
  out.nfps.resize(2, kNumNFPs);
  for (int i = 0; i < kNumNFPs; ++i) out.nfps.col(i) = out.vertices.col(out.nfp_vertex[i]);
  if (!render) return out;

  const float tolerance = kSelfOcclusionToleranceMm * pose.scale;
  const Eigen::RowVectorXf fp_depth = pose.depth(fp3);
  for (int i = 0; i < kNumFPs; ++i) {
    out.fp_self_occluded[i] = !render->visible(out.fps.col(i), fp_depth[i], tolerance);
  }
  for (int i = 0; i < kNumNFPs; ++i) {
    const float d = pose.depth(vertices.col(out.nfp_vertex[i]))[0];
    out.nfp_self_occluded[i] = !render->visible(out.nfps.col(i), d, tolerance);
  }
  return out;
}

}  // namespace shr
