#include "shr/model/yaw_limit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_support.h"

namespace shr {
namespace {

// A sphere's cap about +z (towards a frontal camera) reaching `half_angle` degrees from it,
// then turned by `tilt` degrees about the vertical axis. A convex cap seen from its front
// half never shows its inside; a hemisphere tilted by 40 degrees, turned by more than 50
// away from its tilt, is looked into.
FaceModel sphere_cap(float half_angle, float tilt = 0) {
  constexpr int kRings = 40, kSegments = 64;
  constexpr float kPi = 3.14159265f;
  FaceModel m;
  m.name = "cap";
  m.mean.resize(3, 1 + kRings * kSegments);
  m.mean.col(0) = Eigen::Vector3f(0, 0, 50);
  for (int r = 0; r < kRings; ++r) {
    const float polar = half_angle * kPi / 180 * static_cast<float>(r + 1) / kRings;
    for (int s = 0; s < kSegments; ++s) {
      const float around = 2 * kPi * static_cast<float>(s) / kSegments;
      m.mean.col(1 + r * kSegments + s) = 50 * Eigen::Vector3f(std::sin(polar) * std::cos(around),
                                                               std::sin(polar) * std::sin(around),
                                                               std::cos(polar));
    }
  }
  const float t = tilt * kPi / 180;
  Eigen::Matrix3f turn;
  turn << std::cos(t), 0, std::sin(t), 0, 1, 0, -std::sin(t), 0, std::cos(t);
  m.mean = turn * m.mean;
  std::vector<Eigen::Vector3i> tris;
  const auto at = [](int r, int s) { return 1 + r * kSegments + (s % kSegments); };
  for (int s = 0; s < kSegments; ++s) tris.emplace_back(0, at(0, s), at(0, s + 1));
  for (int r = 0; r + 1 < kRings; ++r) {
    for (int s = 0; s < kSegments; ++s) {
      tris.emplace_back(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      tris.emplace_back(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
  }
  m.triangles.resize(3, static_cast<Eigen::Index>(tris.size()));
  for (size_t i = 0; i < tris.size(); ++i) m.triangles.col(static_cast<Eigen::Index>(i)) = tris[i];
  return m;
}

TEST(YawLimit, ATiltedBowlShowsItsInsideOnceLookedInto) {
  const FaceModel bowl = sphere_cap(90, 40);
  EXPECT_LT(inside_fraction(bowl, 0), 0.01f);
  EXPECT_LT(inside_fraction(bowl, -45), 0.01f);  // its rim still faces away
  EXPECT_LT(inside_fraction(bowl, 45), 0.01f);
  const float looked_into = std::max(inside_fraction(bowl, 70), inside_fraction(bowl, -70));
  EXPECT_GT(looked_into, 0.1f);
}

TEST(YawLimit, IsWhereTheInsideComesIntoView) {
  EXPECT_EQ(yaw_limit(sphere_cap(90, 40), 0), 50.0f);
  EXPECT_EQ(yaw_limit(sphere_cap(90, 20), 0), 70.0f);
  EXPECT_EQ(yaw_limit(sphere_cap(150), 30), 90.0f);  // convex: never looked into
  EXPECT_EQ(yaw_limit(sphere_cap(180), 30), 90.0f);
}

TEST(YawLimit, TheWindingOfTheSourceDoesNotMatter) {
  FaceModel bowl = sphere_cap(90, 40);
  bowl.triangles.row(1).swap(bowl.triangles.row(2));
  EXPECT_EQ(yaw_limit(bowl, 0), 50.0f);
}

TEST(YawLimit, TheDefaultFaceTurnsLessThanThePapersRange) {
  const auto model = test::default_model();
  if (!model) GTEST_SKIP() << "the default model (npm package) is not available here";
  // Side on and level it is a profile; tipped, its rim shows the hollow of its far side.
  EXPECT_LT(inside_fraction(*model, 90, 0), 0.01f);
  EXPECT_GT(inside_fraction(*model, 90, 30), 0.1f);
  EXPECT_GT(inside_fraction(*model, 90, -30), 0.1f);
  EXPECT_LT(inside_fraction(*model, 45, 30), 0.01f);
  const float limit = yaw_limit(*model, 30);
  std::printf("the default face's yaw limit: %.0f degrees\n", limit);
  EXPECT_GE(limit, 45.0f);
  EXPECT_LT(limit, 90.0f);
}

}  // namespace
}  // namespace shr
