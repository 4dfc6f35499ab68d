#include "registration_runs.h"

#include <chrono>

#include "shr/evaluation/metrics.h"

namespace shr::app {

TimedTrace timed_registration(const RegistrationSetup& setup, const Sample& s,
                              const RegistrationModel& model, PolicyKind kind) {
  const auto t0 = std::chrono::steady_clock::now();
  Trace t = setup.register_sample(s, model, kind);
  return {std::move(t), std::chrono::duration<float, std::milli>(std::chrono::steady_clock::now() - t0).count()};
}

DlibErrors dlib_errors(const Sample& s, const DlibShapePredictor& dlib, bool oracle) {
  const DlibBaseline b = dlib_baseline(s, dlib, oracle);
  if (!b.fps) return {{}, true};
  return {point_errors(*b.fps, s.truth->fps, s.omega()), false};
}

Eigen::VectorXf dlib_on_detector_errors(const Sample& s, const DlibShapePredictor& dlib) {
  const std::optional<Eigen::Matrix2Xf> fps = dlib_on_detected_box(s, dlib);
  return fps ? point_errors(*fps, s.truth->fps, s.omega()) : Eigen::VectorXf();
}

}  // namespace shr::app
