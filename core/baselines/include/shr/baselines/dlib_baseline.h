// dlib's 19 FPs of an annotated face, as the landmark comparison (`shr register --dlib`, the
// dataset table) runs it: on the box dlib's predictor was trained from, its own detector's face
// that matches the annotation (the same rule as the networks' crops), else the true landmark
// box in that detector's convention; as an oracle, the true landmark box itself.
#pragma once

#include <Eigen/Core>

#include "shr/baselines/dlib_landmarks.h"
#include "shr/data/sample.h"

namespace shr {

struct DlibBaseline {
  Eigen::Matrix2Xf fps;         // 2 x 19, image pixels
  bool box_from_truth = false;  // the detector found no matching face, or the oracle's box
};

// Throws std::invalid_argument when the sample has no true landmarks.
DlibBaseline dlib_baseline(const Sample& sample, const DlibShapePredictor& dlib, bool oracle = false);

}  // namespace shr
