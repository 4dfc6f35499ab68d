#include "shr/baselines/dlib_face_detector.h"

#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/image_transforms.h>
#include <dlib/opencv/cv_image.h>

#include <stdexcept>

namespace shr {

std::vector<cv::Rect2f> detect_dlib_faces(const cv::Mat& rgb, int upsample) {
  if (rgb.empty() || rgb.type() != CV_8UC3)
    throw std::invalid_argument("dlib's face detector takes an RGB image (8 bits, 3 channels)");
  // A detector scans with buffers of its own: one per thread.
  thread_local dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  dlib::array2d<dlib::rgb_pixel> image;
  dlib::assign_image(image, dlib::cv_image<dlib::rgb_pixel>(rgb));
  dlib::pyramid_down<2> pyramid;
  for (int i = 0; i < upsample; ++i) dlib::pyramid_up(image, pyramid);
  std::vector<cv::Rect2f> faces;
  for (dlib::rectangle r : detector(image)) {
    r = pyramid.rect_down(r, upsample);
    faces.emplace_back(r.left(), r.top(), r.right() - r.left(), r.bottom() - r.top());
  }
  return faces;
}

}  // namespace shr
