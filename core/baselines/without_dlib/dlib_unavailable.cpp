// The dlib baseline in a build without dlib (SHR_WITH_DLIB=OFF): the same interface, so that
// the commands and the viewer build unchanged, and every use says why it cannot run.
#include <stdexcept>

#include "shr/baselines/dlib_face_detector.h"
#include "shr/baselines/dlib_landmarks.h"

namespace shr {

namespace {
[[noreturn]] void no_dlib() {
  throw std::runtime_error("this build has no dlib (configured with SHR_WITH_DLIB=OFF): the dlib "
                           "baseline cannot run; rebuild with -DSHR_WITH_DLIB=ON");
}
}  // namespace

struct DlibShapePredictor::Model {};

DlibShapePredictor::DlibShapePredictor(const std::string&) { no_dlib(); }
DlibShapePredictor::~DlibShapePredictor() = default;
Eigen::Matrix2Xf DlibShapePredictor::predict(const cv::Mat&, const cv::Rect2f&) const { no_dlib(); }

std::vector<cv::Rect2f> detect_dlib_faces(const cv::Mat&, int) { no_dlib(); }

}  // namespace shr
