// A registration's answer in the photo, as others open it: FP-net+SHR's 19 landmarks (the
// paper's Table 2), the 68 iBUG points of the model's landmark table and the model's mesh,
// posed by the best hypothesis. Everything in the photo's own pixels (x right, y down).
#pragma once

#include <Eigen/Core>

#include "shr/registration/hypothesis.h"
#include "shr/registration/trace.h"

namespace shr {

// The registered model shape and the pose that places it: the fitted shape and its pose when
// the trace has one (registered_shape.h), else the registration model's shape and the best
// hypothesis's pose.
struct RegisteredMesh {
  Eigen::Matrix3Xf vertices;  // model frame, millimetres
  WeakPerspective pose;
};
RegisteredMesh registered_mesh(const RegistrationModel& model, const Trace& trace);

// FP-net+SHR (2 x 19): FP-net's detections where an FP is judged visible, the registered
// projection where it is judged occluded (metrics.h's shr_landmarks).
Eigen::Matrix2Xf fp_net_shr_landmarks(const RegistrationModel& model, const Trace& trace);

// The registered mesh's 68 iBUG points (2 x 68, 300-W order): the landmark table's vertices
// projected, the jaw line (1-17) marched to the silhouette for the pose as 300-W annotates
// it (contour.h), not the fixed vertices, which slide behind the cheek as the head turns.
Eigen::Matrix2Xf registered_ibug68(const RegistrationModel& model, const Trace& trace);

// Where a mesh file's vertices go (mesh_export.h): the posed vertices in image pixels with
// depth at the same scale, in one of two right-handed frames that differ by a half turn about x.
enum class MeshFrame {
  // x right, y down (the photo's pixels), z away from the camera: OpenCV's camera axes; the
  // points' x, y are the photo's. Viewers with y up (MeshLab, Blender) show it upside down.
  Image,
  // x right, y up (minus the photo's y), z towards the camera: opens upright and facing the
  // viewer in MeshLab, Blender (OBJ's Y-up import) and glTF viewers.
  YUp,
};

// 3 x N: `vertices` (model frame) posed by `pose` in `frame`.
Eigen::Matrix3Xf posed_vertices(const Eigen::Matrix3Xf& vertices, const WeakPerspective& pose,
                                MeshFrame frame);

}  // namespace shr
