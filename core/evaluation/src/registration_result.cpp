#include "shr/evaluation/registration_result.h"

#include "shr/evaluation/metrics.h"
#include "shr/model/projected_model.h"
#include "shr/registration/registered_shape.h"

namespace shr {

RegisteredMesh registered_mesh(const RegistrationModel& model, const Trace& trace) {
  if (!trace.shape) return {model.vertices, trace.best.pose};
  return {model.model->shape(trace.shape->identity, trace.shape->expression), trace.shape->pose};
}

Eigen::Matrix2Xf fp_net_shr_landmarks(const RegistrationModel& model, const Trace& trace) {
  return shr_landmarks(trace.detected_fps, trace.visible, registered_fps(model, trace));
}

Eigen::Matrix2Xf registered_ibug68(const RegistrationModel& model, const Trace& trace) {
  const RegisteredMesh mesh = registered_mesh(model, trace);
  const FaceModel& face = *model.model;
  const ProjectedModel projected = project_model(face, mesh.vertices, mesh.pose);
  Eigen::Matrix2Xf ibug(2, kNumIbug);
  for (int i = 0; i < kNumIbug; ++i) ibug.col(i) = projected.vertices.col(face.landmarks.ibug68[i]);
  for (int k = 0; k < kNumNFPs; ++k) {
    const NfpDefinition& d = nfp_layout()[k];
    if (d.kind == NfpKind::Contour) ibug.col(d.ibug - 1) = projected.nfps.col(k);
  }
  return ibug;
}

Eigen::Matrix3Xf posed_vertices(const Eigen::Matrix3Xf& vertices, const WeakPerspective& pose,
                                MeshFrame frame) {
  Eigen::Matrix3Xf out(3, vertices.cols());
  out.topRows<2>() = pose.project(vertices);
  out.row(2) = -pose.depth(vertices);  // depth grows towards the camera; z here grows away
  if (frame == MeshFrame::YUp) out.bottomRows<2>() *= -1.0f;  // the half turn about x
  return out;
}

}  // namespace shr
