// What `shr register` and `shr report` run for each sample beyond the registration itself:
// its time, and dlib's landmark errors as the comparisons run it.
#pragma once

#include <Eigen/Core>

#include "shr/baselines/dlib_baseline.h"
#include "shr/registration/registration_setup.h"

namespace shr::app {

struct TimedTrace {
  Trace trace;
  float ms = 0;  // the registration's time
};

TimedTrace timed_registration(const RegistrationSetup& setup, const Sample& sample,
                              const RegistrationModel& model, PolicyKind kind);

// dlib's 19 FPs' errors over ω (dlib_baseline.h; with `oracle`, on the true landmark box;
// empty where dlib's detector missed the face). The sample must have true landmarks.
struct DlibErrors {
  Eigen::VectorXf errors;
  bool missed = false;
};

DlibErrors dlib_errors(const Sample& sample, const DlibShapePredictor& dlib, bool oracle);

// dlib's errors on the networks' face detector's box (dlib_on_detected_box); empty where the
// sample's box was not detected.
Eigen::VectorXf dlib_on_detector_errors(const Sample& sample, const DlibShapePredictor& dlib);

}  // namespace shr::app
