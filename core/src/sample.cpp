#include "shr/sample.h"

namespace shr {

cv::Rect2f bounding_box(const Eigen::Matrix2Xf& points) {
  if (points.cols() == 0) return {};
  const Eigen::Vector2f lo = points.rowwise().minCoeff(), hi = points.rowwise().maxCoeff();
  return {lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y()};
}

cv::Rect2f landmark_roi(const Eigen::Matrix2Xf& fps, const Eigen::Matrix2Xf& nfps) {
  Eigen::Matrix2Xf all(2, fps.cols() + nfps.cols());
  all << fps, nfps;
  return bounding_box(all);
}

}  // namespace shr
