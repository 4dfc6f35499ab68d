// dlib's 19 FPs of an annotated face, as the landmark comparison (`shr register --dlib`, the
// dataset table) runs it: on the box dlib's predictor was trained from, its own detector's face
// that matches the annotation (the same rule as the networks' crops; none: dlib does not find
// the face, as its users would not); as an oracle, the true landmark box itself.
#pragma once

#include <Eigen/Core>

#include "shr/baselines/dlib_landmarks.h"
#include "shr/data/sample.h"

namespace shr {

struct DlibBaseline {
  std::optional<Eigen::Matrix2Xf> fps;  // 2 x 19, image pixels; none: dlib's detector missed the face
  bool box_from_truth = false;          // the oracle's box
};

// Throws std::invalid_argument when the sample has no true landmarks.
DlibBaseline dlib_baseline(const Sample& sample, const DlibShapePredictor& dlib, bool oracle = false);

// dlib's 19 FPs (2 x 19) on the box another face detector found: its landmark box (the
// sample's face_box, where the networks' crop came from) moved into dlib's box convention by
// kDlibOffsets. None unless the sample's box was detected (box_from "detected").
std::optional<Eigen::Matrix2Xf> dlib_on_detected_box(const Sample& sample, const DlibShapePredictor& dlib);

}  // namespace shr
