#include "shr/model/face_model.h"

#include <gtest/gtest.h>

#include <cmath>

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

// A U-shaped face: the 17 contour points on a half circle of radius 50 mm in z = 0 (iBUG 1
// at (-50, 0), the chin at (0, -50), iBUG 17 at (50, 0)), in front of them (z = 10) a 5 mm
// grid of interior vertices. The other 51 iBUG points sit on interior vertices.
struct UFace {
  Eigen::Matrix3Xf vertices;
  std::vector<int> ibug68;
  UFace() {
    std::vector<Eigen::Vector3f> v;
    for (int i = 0; i < 17; ++i) {
      const float a = static_cast<float>(M_PI) * i / 16.0f;
      v.emplace_back(-50.0f * std::cos(a), -50.0f * std::sin(a), 0.0f);
    }
    for (int y = -45; y <= 0; y += 5) {
      for (int x = -45; x <= 45; x += 5) {
        if (x * x + y * y < 48 * 48) v.emplace_back(x, y, 10.0f);
      }
    }
    vertices.resize(3, static_cast<Eigen::Index>(v.size()));
    for (size_t i = 0; i < v.size(); ++i) vertices.col(static_cast<Eigen::Index>(i)) = v[i];
    for (int i = 0; i < 68; ++i) ibug68.push_back(i < 17 ? i : 17 + i);
  }
};

TEST(LandmarkTable, SteepContourPointsGetAHorizontalCandidateLine) {
  const UFace face;
  const LandmarkTable t = make_landmark_table(face.ibug68, face.vertices);
  // contour_03 (iBUG 3) is at 22.5 degrees: (-46.2, -19.1). Within +-2 mm (4% of the 50 mm
  // face) lies the interior row y = -20; from half its |x| (23.1) outwards that row holds
  // x = -25 ... -40 (-45 is outside the circle), then comes the point itself.
  const std::vector<int>& line = t.nfp[2];
  ASSERT_EQ(line.size(), 5u);
  EXPECT_EQ(line.back(), 2);
  for (size_t k = 0; k + 1 < line.size(); ++k) {
    EXPECT_FLOAT_EQ(face.vertices(1, line[k]), -20.0f);
    EXPECT_FLOAT_EQ(face.vertices(0, line[k]), -25.0f - 5.0f * static_cast<float>(k));
  }
  // The mirror point on the subject's left takes the mirror line.
  ASSERT_EQ(t.nfp[14].size(), 5u);
  EXPECT_FLOAT_EQ(face.vertices(0, t.nfp[14][0]), 25.0f);
}

TEST(LandmarkTable, FlatContourPointsAndTheChinKeepTheirVertex) {
  const UFace face;
  const LandmarkTable t = make_landmark_table(face.ibug68, face.vertices);
  for (int i : {6, 7, 8, 9, 10}) EXPECT_EQ(t.nfp[i], std::vector<int>{i}) << "contour " << i + 1;
  EXPECT_EQ(t.nfp[17], std::vector<int>{face.ibug68[27]});  // nose ridge: its own vertex
}

}  // namespace
}  // namespace shr
