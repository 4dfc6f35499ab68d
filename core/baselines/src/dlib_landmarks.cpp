#include "shr/baselines/dlib_landmarks.h"

#include <dlib/image_processing.h>
#include <dlib/opencv/cv_image.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace shr {

struct DlibShapePredictor::Model {
  dlib::shape_predictor predictor;
};

DlibShapePredictor::DlibShapePredictor(const std::string& path) : model_(std::make_unique<Model>()) {
  if (!std::filesystem::exists(path))
    throw std::runtime_error(path + ": no dlib shape predictor (Debian's libdlib-data has it)");
  try {
    dlib::deserialize(path) >> model_->predictor;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not a dlib shape predictor (" + e.what() + ")");
  }
  if (model_->predictor.num_parts() != 68)
    throw std::runtime_error(path + ": a shape predictor of " +
                             std::to_string(model_->predictor.num_parts()) + " points, not 68");
}

DlibShapePredictor::~DlibShapePredictor() = default;

Eigen::Matrix2Xf DlibShapePredictor::predict(const cv::Mat& rgb, const cv::Rect2f& box) const {
  if (rgb.empty() || rgb.type() != CV_8UC3)
    throw std::invalid_argument("dlib's shape predictor takes an RGB image (8 bits, 3 channels)");
  const dlib::cv_image<dlib::rgb_pixel> image(rgb);
  const dlib::rectangle r(std::lround(box.x), std::lround(box.y), std::lround(box.br().x),
                          std::lround(box.br().y));
  const dlib::full_object_detection d = model_->predictor(image, r);
  Eigen::Matrix2Xf out(2, 68);
  for (int i = 0; i < 68; ++i) out.col(i) << d.part(i).x(), d.part(i).y();
  return out;
}

}  // namespace shr
