// Pose hypotheses (Section 3.4): the weak-perspective P fitted to x_h = [x_c; x_v] (the
// SensiblePoints and the visible FPs) and the model's landmarks projected by it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "shr/model/face_model.h"
#include "shr/model/weak_perspective.h"

namespace shr {

// The model being registered: a shape of a FaceModel (the personalised shape when it is
// known, the mean otherwise) and its 3D FPs (y_a).
struct RegistrationModel {
  const FaceModel* model = nullptr;
  Eigen::Matrix3Xf vertices;
  Eigen::Matrix3Xf fps;  // 3 x 19

  RegistrationModel(const FaceModel& m, Eigen::Matrix3Xf shape);
};

struct Hypothesis {
  WeakPerspective pose;
  Eigen::Matrix2Xf fps;   // P · y_a, 2 x 19
  Eigen::Matrix2Xf nfps;  // P · y_b, 2 x 21 (contour NFPs marched for the pose)
};

// Projects the model's landmarks; only the landmark vertices are projected, not the mesh.
Hypothesis project_hypothesis(const RegistrationModel& model, const WeakPerspective& pose);
// The same into `h`, whose matrices keep their storage (the refinement projects every move).
void project_hypothesis(const RegistrationModel& model, const WeakPerspective& pose, Hypothesis& h);

// x_h = [x_c; x_v]: the SPs at `sp_positions` (2 x N) stand in for their FPs `sp_fps`; the
// other FPs take part where `visible`, at their detected positions `fps` (2 x 19).
// Throws std::invalid_argument (weak_perspective.h) when fewer than 4 points remain.
WeakPerspective fit_hypothesis(const RegistrationModel& model, const std::vector<int>& sp_fps,
                               const Eigen::Matrix2Xf& sp_positions, const Eigen::Matrix2Xf& fps,
                               const std::array<bool, kNumFPs>& visible);

}  // namespace shr
