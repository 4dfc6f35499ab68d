#include <cmath>
#include <stdexcept>
#include <string>

#include "shr/common/json_file.h"
#include "shr/common/limits.h"
#include "shr/data/sample.h"

namespace shr {

namespace {

void fail(const std::string& field, const std::string& why) {
  throw std::invalid_argument("truth." + field + " " + why);
}

bool in_image_range(float v) { return std::abs(v) <= limits::kMaxCoordinate; }  // false for NaN

void check_points(const std::string& field, const Eigen::Matrix2Xf& points) {
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    if (!in_image_range(points(0, i)) || !in_image_range(points(1, i)))
      fail(field, "point " + std::to_string(i) + " is not finite or lies outside +-" +
                      std::to_string(static_cast<int>(limits::kMaxCoordinate)) + " pixels");
  }
}

void check_coefficients(const std::string& field, const Eigen::VectorXf& c) {
  if (static_cast<size_t>(c.size()) > limits::kMaxBasisComponents)
    fail(field, "has " + std::to_string(c.size()) + " coefficients; at most " +
                    std::to_string(limits::kMaxBasisComponents) + " are read");
  if (!c.allFinite()) fail(field, "holds NaN or Inf");
}

void check_pose(const WeakPerspective& camera) {
  if (!(camera.scale > 0 && std::isfinite(camera.scale)))
    fail("pose.scale", "must be positive and finite");
  if (const std::string problem = rotation_problem(camera.rotation); !problem.empty())
    fail("pose.rotation", problem);
  check_points("pose.translation", camera.translation);
}

}  // namespace

void validate(const GroundTruth& t) {
  check_points("fps", t.fps);
  check_points("nfps", t.nfps);
  if (t.pose) check_pose(t.pose->camera);
  check_coefficients("identity", t.identity);
  check_coefficients("expression", t.expression);
}

}  // namespace shr
