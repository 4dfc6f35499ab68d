// A registration's answer in the photo (registration_result.h): FP-net+SHR's 19 FPs, the
// model's 68 iBUG points and the posed mesh, against projections computed here by hand from
// a known pose, through the .pts files they are written as.
#include "shr/evaluation/registration_result.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "shr/data/ibug_pts.h"
#include "test_support.h"

namespace shr {
namespace {

// P [y; 1] written out: x = s R_1 y + t_x, and y = -s R_2 y + t_y (the image's y points down).
Eigen::Vector2f by_hand(const WeakPerspective& p, const Eigen::Vector3f& y) {
  return {p.scale * p.rotation.row(0).dot(y) + p.translation.x(),
          -p.scale * p.rotation.row(1).dot(y) + p.translation.y()};
}

class RegistrationResult : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = test::default_model();
    if (!model_) GTEST_SKIP() << "the default model (npm package) is not available here";
    registration_.emplace(*model_, model_->mean);
    trace_.best.pose = WeakPerspective::from_angles(3.5f, 40.0f, -6.0f, 9.0f, {412.25f, 301.75f});
    trace_.best.valid = true;
    trace_.detected_fps.resize(2, kNumFPs);
    for (int k = 0; k < kNumFPs; ++k) {
      trace_.detected_fps.col(k) << 100.0f + 5 * k, 200.0f - 2 * k;
      trace_.visible[k] = k % 3 != 0;
    }
  }
  std::optional<FaceModel> model_;
  std::optional<RegistrationModel> registration_;
  Trace trace_;
};

TEST_F(RegistrationResult, SixtyEightPointsAreTheTablesVerticesProjected) {
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "face.pts").string();
  write_pts(path, registered_ibug68(*registration_, trace_));
  const Eigen::Matrix2Xf back = read_pts(path);
  const LandmarkTable& table = model_->landmarks;
  int jaw_marched = 0;
  for (int i = 0; i < kNumIbug; ++i) {
    const Eigen::Vector2f fixed = by_hand(trace_.best.pose, model_->mean.col(table.ibug68[i]));
    if (i >= 17) {  // not the jaw: the table's own vertex
      EXPECT_LT((back.col(i) - fixed).norm(), 1e-3f) << "iBUG " << i + 1;
      continue;
    }
    // The jaw: one vertex of its NFP's candidate line, the silhouette's for this pose.
    float nearest = INFINITY;
    for (int v : table.nfp[i]) nearest = std::min(nearest, (back.col(i) - by_hand(trace_.best.pose, model_->mean.col(v))).norm());
    EXPECT_LT(nearest, 1e-3f) << "iBUG " << i + 1;
    jaw_marched += (back.col(i) - fixed).norm() > 1.0f;
  }
  EXPECT_GT(jaw_marched, 0) << "at yaw 40 the far cheek's silhouette is not the frontal jaw line";
}

TEST_F(RegistrationResult, NineteenFpsAreDetectionsWhereVisibleElseTheProjection) {
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "face.fps.pts").string();
  write_pts(path, fp_net_shr_landmarks(*registration_, trace_));
  const Eigen::Matrix2Xf back = read_pts(path, kNumFPs);
  const Eigen::Matrix3Xf fps3d = model_->fp_points(model_->mean);
  for (int k = 0; k < kNumFPs; ++k) {
    const Eigen::Vector2f expected =
        trace_.visible[k] ? Eigen::Vector2f(trace_.detected_fps.col(k)) : by_hand(trace_.best.pose, fps3d.col(k));
    EXPECT_LT((back.col(k) - expected).norm(), 1e-3f) << "FP " << k;
  }
}

TEST_F(RegistrationResult, TheFittedShapeAndItsPoseWinWhenThereIsOne) {
  RegisteredShape shape;
  shape.pose = WeakPerspective::from_angles(2.0f, 0, 0, 0, {50, 60});
  trace_.shape = shape;  // no coefficients: the mean shape, but under the fit's own pose
  const RegisteredMesh mesh = registered_mesh(*registration_, trace_);
  EXPECT_EQ(mesh.pose.matrix(), shape.pose.matrix());
  EXPECT_LT((mesh.vertices - model_->mean).cwiseAbs().maxCoeff(), 1e-5f);
}

TEST(PosedVertices, ArePixelsWithDepthAtTheSameScaleInARightHandedFrame) {
  const WeakPerspective p = WeakPerspective::from_angles(2.0f, 0, 0, 0, {100, 50});
  const Eigen::Vector3f y(1, 2, 3);  // mm: the subject's left, up, towards the camera
  EXPECT_TRUE(posed_vertices(y, p, MeshFrame::Image).isApprox(Eigen::Vector3f(102, 46, -6)));
  EXPECT_TRUE(posed_vertices(y, p, MeshFrame::YUp).isApprox(Eigen::Vector3f(102, -46, 6)));
  // Both frames turn the model (no mirror): a triangle keeps its winding's normal, which
  // faces the camera (-z in the image frame, +z in the y-up one).
  Eigen::Matrix3f t;
  t << 0, 1, 0, 0, 0, 1, 0, 0, 0;  // columns: corners in the model's z = 0 plane, normal +z
  for (const MeshFrame f : {MeshFrame::Image, MeshFrame::YUp}) {
    const Eigen::Matrix3Xf q = posed_vertices(t, p, f);
    const Eigen::Vector3f a = q.col(1) - q.col(0), b = q.col(2) - q.col(0);
    const Eigen::Vector3f n = a.cross(b);
    EXPECT_FLOAT_EQ(n.z(), f == MeshFrame::Image ? -4.0f : 4.0f);
  }
}

}  // namespace
}  // namespace shr
