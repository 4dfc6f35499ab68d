#include "shr/face_model.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace shr {
namespace {

FaceModel grid_model() {
  const test::GridMesh g = test::grid_mesh();
  FaceModel m;
  m.source = "grid";
  m.mean = g.vertices;
  m.triangles = g.triangles;
  std::vector<int> ids(68);
  for (int i = 0; i < 68; ++i) ids[i] = i;
  m.landmarks = make_landmark_table(ids, m.mean);
  return m;
}

TEST(FaceModel, ShapeAddsScaledBasisColumns) {
  FaceModel m = grid_model();
  const int n3 = 3 * m.vertex_count();
  m.identity = LinearBasis{Eigen::MatrixXf::Zero(n3, 2), Eigen::Vector2f(4.0f, 9.0f), {}};
  m.identity->basis(0, 0) = 1.0f;  // unit column: vertex 0's x
  m.identity->basis(4, 1) = 1.0f;  // vertex 1's y
  const Eigen::Matrix3Xf s = m.shape(Eigen::Vector2f(0.5f, -1.0f));
  // offset = basis * (sqrt(variance) .* alpha) = (2 * 0.5) on x0, (3 * -1) on y1
  EXPECT_FLOAT_EQ(s(0, 0) - m.mean(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(s(1, 1) - m.mean(1, 1), -3.0f);
  EXPECT_FLOAT_EQ((s - m.mean).cwiseAbs().sum(), 4.0f);
}

TEST(FaceModel, ShapeRejectsTooManyCoefficients) {
  const FaceModel m = grid_model();
  EXPECT_THROW(m.shape(Eigen::VectorXf::Ones(3)), std::invalid_argument);
}

TEST(FaceModel, FpPointsAverageTheirVertices) {
  const FaceModel m = grid_model();
  const Eigen::Matrix3Xf fp = m.fp_points(m.mean);
  // eye centre (FP 7) averages iBUG 38, 39, 41, 42 -> vertices 37, 38, 40, 41
  const Eigen::Vector3f expected =
      (m.mean.col(37) + m.mean.col(38) + m.mean.col(40) + m.mean.col(41)) / 4.0f;
  EXPECT_LT((fp.col(7) - expected).norm(), 1e-5f);
  EXPECT_LT((fp.col(kChinFp) - m.mean.col(8)).norm(), 1e-6f);
}

TEST(FaceModel, ValidateNamesWhatIsWrong) {
  FaceModel m = grid_model();
  m.validate();
  m.triangles(1, 3) = 1000;
  try {
    m.validate();
    FAIL() << "a triangle index outside the mesh was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("triangle index"), std::string::npos) << e.what();
  }
  m = grid_model();
  m.mean(0, 5) = std::nanf("");
  EXPECT_THROW(m.validate(), std::invalid_argument);
  m = grid_model();
  m.landmarks.fp[3].clear();
  try {
    m.validate();
    FAIL() << "an empty landmark was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("l_brow_inner"), std::string::npos) << e.what();
  }
}

TEST(LandmarkTable, RejectsIdsOutsideTheMesh) {
  const test::GridMesh g = test::grid_mesh();
  std::vector<int> ids(68, 0);
  ids[20] = 100;
  EXPECT_THROW(make_landmark_table(ids, g.vertices), std::invalid_argument);
  EXPECT_THROW(make_landmark_table(std::vector<int>(67, 0), g.vertices), std::invalid_argument);
}

}  // namespace
}  // namespace shr
