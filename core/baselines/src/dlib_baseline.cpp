#include "shr/baselines/dlib_baseline.h"

#include <cstdlib>
#include <stdexcept>

#include "shr/baselines/dlib_face_detector.h"
#include "shr/model/landmark_layout.h"

namespace shr {

std::string default_dlib_predictor() {
  if (const char* env = std::getenv("SHR_DLIB_PREDICTOR"); env && *env) return env;
  return "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";
}

std::optional<cv::Rect2f> dlib_face_of_annotation(const cv::Mat& rgb, const cv::Rect2f& truth) {
  return matching_face(detect_dlib_faces(rgb), kDlibOffsets, truth);
}

DlibBaseline dlib_baseline(const Sample& s, const DlibShapePredictor& dlib, bool oracle) {
  if (!s.truth) throw std::invalid_argument(s.id + ": dlib's baseline needs the true landmarks for its box");
  const cv::Rect2f truth = landmark_roi(s.truth->fps, s.truth->nfps);
  DlibBaseline b;
  cv::Rect2f box = truth;
  b.box_from_truth = true;
  if (!oracle) {
    const std::optional<cv::Rect2f> face = dlib_face_of_annotation(s.image, truth);
    if (!face) return {std::nullopt, false};
    box = *face, b.box_from_truth = false;
  }
  b.fps = fps_from_ibug68(dlib.predict(s.image, box));
  return b;
}

std::optional<Eigen::Matrix2Xf> dlib_on_detected_box(const Sample& s, const DlibShapePredictor& dlib) {
  if (box_from(s) != "detected" || s.image.empty()) return std::nullopt;
  return fps_from_ibug68(dlib.predict(s.image, face_box_of_landmarks(face_box(s), kDlibOffsets)));
}

}  // namespace shr
