#include "shr/evaluation/metrics.h"

#include <gtest/gtest.h>

#include "synthetic_faces.h"

namespace shr {
namespace {

using Metrics = test::SyntheticFaces;

TEST_F(Metrics, NrmeIsZeroAtTheTruePoseAndGrowsAway) {
  const Sample s = sample(5, 0);
  const RegistrationModel m = registration_model(s);
  EXPECT_NEAR(nrme(m, s.truth->pose->camera, *s.truth, s.omega()), 0.0f, 1e-5f);
  WeakPerspective off = s.truth->pose->camera;
  off.translation.x() += 0.05f * s.omega();
  EXPECT_NEAR(nrme(m, off, *s.truth, s.omega()), 0.05f, 1e-4f);  // every point moved by 0.05 ω
  Eigen::Matrix2Xf a(2, 2), b(2, 2);
  a << 0, 0, 0, 0;
  b << 3, 0, 4, 10;
  EXPECT_FLOAT_EQ(nme(a, b, 5.0f), (5.0f + 10.0f) / 2 / 5.0f);
  EXPECT_FLOAT_EQ(failure_rate({0.01f, 0.05f, 0.02f, 0.3f}, 0.04f), 0.5f);
  EXPECT_TRUE(point_errors(a, b, 5.0f).isApprox(Eigen::Vector2f(1.0f, 2.0f)));
  // FP-net+SHR: the detections where visible, the model's projection where judged occluded.
  const Eigen::Matrix2Xf detected = Eigen::Matrix2Xf::Zero(2, kNumFPs);
  const Eigen::Matrix2Xf projected = Eigen::Matrix2Xf::Ones(2, kNumFPs);
  std::array<bool, kNumFPs> visible;
  visible.fill(true);
  visible[4] = false;
  const Eigen::Matrix2Xf shr = shr_landmarks(detected, visible, projected);
  EXPECT_EQ(shr.col(4), Eigen::Vector2f(1, 1));
  EXPECT_EQ(shr.col(3), Eigen::Vector2f(0, 0));
  EXPECT_EQ(shr.cwiseAbs().sum(), 2.0f);
}

}  // namespace
}  // namespace shr
