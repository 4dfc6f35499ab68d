// The baseline landmark detector of the comparison: dlib's 68-point shape predictor
// (an ensemble of regression trees, Kazemi and Sullivan 2014), the model Debian ships in
// libdlib-data. It was trained on iBUG 300-W, so ../shared's 300-W photos are its training
// data: its figures there are optimistic. Lives in shr_dlib, apart from the engine.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

namespace shr {

// /usr/share/dlib/shape_predictor_68_face_landmarks.dat; SHR_DLIB_PREDICTOR overrides it.
std::string default_dlib_predictor();

class DlibShapePredictor {
 public:
  // Throws std::runtime_error naming the file when it is missing or not a shape predictor.
  explicit DlibShapePredictor(const std::string& path = default_dlib_predictor());
  ~DlibShapePredictor();

  // The 68 points (2 x 68, 300-W order, our pixel convention) of the face in `box` (the face's
  // box, image pixels) of an RGB image. Thread-safe.
  Eigen::Matrix2Xf predict(const cv::Mat& rgb, const cv::Rect2f& box) const;

 private:
  struct Model;
  std::unique_ptr<Model> model_;
};

}  // namespace shr
