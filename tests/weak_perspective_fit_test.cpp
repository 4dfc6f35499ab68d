#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "shr/model/weak_perspective.h"
#include "test_support.h"

namespace shr {
namespace {

// Twelve points spread in 3D like a face's landmarks (mm).
Eigen::Matrix3Xf face_like_points() {
  Eigen::Matrix3Xf p(3, 12);
  p << -45, -20, 20, 45, -30, 30, 0, 0, -25, 25, 0, 0,     //
      35, 38, 38, 35, 30, 30, 5, -10, -35, -35, -40, -75,  //
      80, 100, 100, 80, 90, 90, 130, 110, 100, 100, 105, 100;
  return p;
}

TEST(WeakPerspectiveFit, RecoversAKnownPoseExactly) {
  const Eigen::Matrix3Xf y = face_like_points();
  for (const Eigen::Vector3f angles :
       {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(35, -8, 6), Eigen::Vector3f(-70, 20, -25),
        Eigen::Vector3f(85, -30, 30)}) {
    const auto truth =
        WeakPerspective::from_angles(1.7f, angles[0], angles[1], angles[2], {128, 120});
    const WeakPerspective fit = fit_weak_perspective(truth.project(y), y);
    EXPECT_NEAR(fit.scale, 1.7f, 1e-4f);
    EXPECT_LT((fit.rotation - truth.rotation).norm(), 1e-4f);
    EXPECT_LT((fit.translation - truth.translation).norm(), 1e-2f);
    EXPECT_LT((fit.angles() - angles).norm(), 1e-2f) << angles.transpose();
    EXPECT_NEAR(fit.rotation.determinant(), 1.0f, 1e-5f);
  }
}

TEST(WeakPerspectiveFit, ErrorGrowsWithTheNoiseNotBeyondIt) {
  const Eigen::Matrix3Xf y = face_like_points();
  const auto truth = WeakPerspective::from_angles(2.0f, 30, 10, -5, {128, 128});
  std::mt19937_64 rng(4);
  for (float sigma : {0.5f, 2.0f}) {
    std::normal_distribution<float> n(0.0f, sigma);
    Eigen::Matrix2Xf x = truth.project(y);
    for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] += n(rng);
    const WeakPerspective fit = fit_weak_perspective(x, y);
    // The reprojection error stays at the noise level (RMS of 2D noise is sigma * sqrt(2)).
    const float rms = std::sqrt((fit.project(y) - truth.project(y)).colwise().squaredNorm().mean());
    EXPECT_LT(rms, 1.5f * sigma) << "sigma " << sigma;
    EXPECT_GT(rms, 0.05f * sigma);
  }
}

TEST(WeakPerspectiveFit, ZeroWeightsIgnoreOutliers) {
  const Eigen::Matrix3Xf y = face_like_points();
  const auto truth = WeakPerspective::from_angles(1.0f, -20, 5, 3, {100, 100});
  Eigen::Matrix2Xf x = truth.project(y);
  x.col(3) += Eigen::Vector2f(80, -60);  // a wild detection
  Eigen::VectorXf w = Eigen::VectorXf::Ones(12);
  w[3] = 0;
  EXPECT_LT((fit_weak_perspective(x, y, w).rotation - truth.rotation).norm(), 1e-4f);
  EXPECT_GT((fit_weak_perspective(x, y).rotation - truth.rotation).norm(), 1e-2f);
}

TEST(WeakPerspectiveFit, RefusesWhatCannotDetermineAPose) {
  const Eigen::Matrix3Xf y = face_like_points();
  const Eigen::Matrix2Xf x = WeakPerspective::from_angles(1, 0, 0, 0, {}).project(y);
  EXPECT_NE(test::error_message([&] {
              fit_weak_perspective(x.leftCols(3), y.leftCols(3));
            }).find("3 points, at least 4 are needed"),
            std::string::npos);
  Eigen::Matrix3Xf flat = y;
  flat.row(2).setConstant(100);  // coplanar
  EXPECT_THROW(fit_weak_perspective(x, flat), std::invalid_argument);
  Eigen::Matrix2Xf bad = x;
  bad(0, 2) = std::nanf("");
  EXPECT_THROW(fit_weak_perspective(bad, y), std::invalid_argument);
  EXPECT_THROW(fit_weak_perspective(x, y.leftCols(5)), std::invalid_argument);
  EXPECT_THROW(fit_weak_perspective(Eigen::Matrix2Xf::Constant(2, 12, 7.0f), y),
               std::invalid_argument);
}

}  // namespace
}  // namespace shr
