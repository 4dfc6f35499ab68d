#include "shr/registration/registered_shape.h"

#include <stdexcept>

namespace shr {

ShapeFitSettings registered_shape_settings() {
  ShapeFitSettings s;
  s.identity_regulariser = 10.0f;
  s.expression_regulariser = 1e5f;  // holds the expression at the mean
  return s;
}

std::optional<RegisteredShape> fit_registered_shape(const RegistrationModel& model,
                                                    const Trace& trace,
                                                    const ShapeFitSettings& settings) {
  LandmarkTargets targets;
  targets.fps = trace.detected_fps;
  targets.nfps = Eigen::Matrix2Xf(2, 0);
  targets.fp_weights = Eigen::VectorXf::Zero(kNumFPs);
  for (int k = 0; k < kNumFPs; ++k) targets.fp_weights[k] = trace.visible[k] ? 1.0f : 0.0f;
  const Eigen::Matrix2Xf& sps = best_sp_positions(trace);
  if (!trace.best.fallback) {
    for (size_t j = 0; j < trace.sp_fps.size(); ++j) {
      targets.fps.col(trace.sp_fps[j]) = sps.col(static_cast<Eigen::Index>(j));
      targets.fp_weights[trace.sp_fps[j]] = 1.0f;
    }
  } else {
    targets.fp_weights.setOnes();  // FP(All) answered: every detection counts
  }
  try {
    const ShapeFit fit = fit_shape(*model.model, targets, settings);
    return RegisteredShape{fit.identity, fit.expression, fit.pose,
                           fit.pose.project(model.model->fp_points(fit.vertices))};
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

Eigen::Matrix2Xf registered_fps(const RegistrationModel& model, const Trace& trace) {
  return trace.shape ? trace.shape->fps : trace.best.pose.project(model.fps);
}

}  // namespace shr
