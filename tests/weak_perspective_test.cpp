#include "shr/model/weak_perspective.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <string>

namespace shr {
namespace {

// The nose direction (+z, 10 mm) and the subject's left (+x) under known poses, scale 2,
// principal point (100, 50): worked out by hand from the conventions in the header.
struct Case {
  const char* name;
  float yaw, pitch, roll;
  Eigen::Vector3f point;
  Eigen::Vector2f expected;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class KnownPoses : public ::testing::TestWithParam<Case> {};

TEST_P(KnownPoses, ProjectAsTheConventionsSay) {
  const Case c = GetParam();
  const auto p = WeakPerspective::from_angles(2.0f, c.yaw, c.pitch, c.roll, {100.0f, 50.0f});
  const Eigen::Vector2f x = p.project(c.point).col(0);
  EXPECT_NEAR(x.x(), c.expected.x(), 1e-4f);
  EXPECT_NEAR(x.y(), c.expected.y(), 1e-4f);
}

INSTANTIATE_TEST_SUITE_P(
    WeakPerspective, KnownPoses,
    ::testing::Values(
        Case{"x_is_image_right", 0, 0, 0, {10, 0, 0}, {120, 50}},  // subject's left is the image's
                                                                   // right
        Case{"y_is_image_up", 0, 0, 0, {0, 10, 0}, {100, 30}},     // model up is image up (y down)
        Case{"depth_is_dropped", 0, 0, 0, {0, 0, 10}, {100, 50}},  // depth does not move a point
        Case{"yaw90", 90, 0, 0, {0, 0, 10}, {120, 50}},    // yaw > 0: the nose turns image-right
        Case{"pitch90", 0, 90, 0, {0, 0, 10}, {100, 70}},  // pitch > 0: the nose turns down
        Case{
            "roll90", 0, 0, 90, {10, 0, 0}, {100, 30}},  // roll > 0: counter-clockwise in the image
        Case{"yaw30", 30, 0, 0, {0, 0, 10}, {110, 50}}),  // 2 * 10 * sin 30
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(WeakPerspective, MatrixAgreesWithProject) {
  const auto p = WeakPerspective::from_angles(1.7f, 25, -12, 8, {320, 240});
  Eigen::Matrix3Xf points(3, 4);
  points << 1, -40, 30, 0, 2, 10, -60, 0, 3, 80, 20, 0;
  const Eigen::Matrix2Xf direct = p.project(points);
  const Eigen::Matrix<float, 2, 4> m = p.matrix();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2f via = m * points.col(i).homogeneous();
    EXPECT_LT((via - direct.col(i)).norm(), 1e-4f);
  }
}

TEST(WeakPerspective, RowsAreAScaledOrthonormalPair) {
  const auto p = WeakPerspective::from_angles(3.0f, 70, 20, -15, {0, 0});
  const Eigen::Matrix<float, 2, 3> a = p.matrix().leftCols<3>() / 3.0f;
  EXPECT_NEAR(a.row(0).norm(), 1.0f, 1e-5f);
  EXPECT_NEAR(a.row(1).norm(), 1.0f, 1e-5f);
  EXPECT_NEAR(a.row(0).dot(a.row(1)), 0.0f, 1e-5f);
}

TEST(WeakPerspective, DepthGrowsTowardsTheCamera) {
  const auto p = WeakPerspective::from_angles(2.0f, 0, 0, 0, {0, 0});
  Eigen::Matrix3Xf points(3, 2);
  points << 0, 0, 0, 0, 10, -10;
  const Eigen::RowVectorXf d = p.depth(points);
  EXPECT_FLOAT_EQ(d[0], 20.0f);
  EXPECT_FLOAT_EQ(d[1], -20.0f);
}

}  // namespace
}  // namespace shr
