#include <gtest/gtest.h>
#include <matio.h>

#include <vector>

#include "shr/model/face_model_io.h"
#include "test_support.h"

namespace shr {
namespace {

void write_variable(mat_t* mat, const char* name, std::vector<double> data, size_t rows,
                    size_t cols) {
  size_t dims[2] = {rows, cols};
  matvar_t* var = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data.data(), 0);
  Mat_VarWrite(mat, var, MAT_COMPRESSION_NONE);
  Mat_VarFree(var);
}

struct Layout {
  bool with_tl = true;
  bool zero_index = false;  // a 0 in tl (it is 1-based)
  size_t pc_rows_less = 0;  // a shapePC with the wrong number of rows
  bool fractional_index = false;  // a 1.5 in tl
};

// The BFM2009 layout: shapeMU 3N x 1, shapePC 3N x K, shapeEV K x 1 (standard deviations),
// tl M x 3 (1-based), texMU 3N x 1 (0-255); MATLAB is column-major like Eigen.
void write_bfm2009(const std::string& path, const Layout& layout) {
  const test::GridMesh g = test::grid_mesh();
  const size_t n3 = 3 * g.vertices.cols(), m = g.triangles.cols();
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  write_variable(mat, "shapeMU", std::vector<double>(g.vertices.data(), g.vertices.data() + n3), n3,
                 1);
  std::vector<double> pc((n3 - layout.pc_rows_less) * 2, 0.0);
  pc[3] = 1.0;                               // component 0: vertex 1's x
  pc[(n3 - layout.pc_rows_less) + 5] = 1.0;  // component 1: vertex 1's z
  write_variable(mat, "shapePC", pc, n3 - layout.pc_rows_less, 2);
  write_variable(mat, "shapeEV", {3.0, 0.5}, 2, 1);
  if (layout.with_tl) {
    std::vector<double> tl(m * 3);
    for (size_t t = 0; t < m; ++t) {
      for (size_t k = 0; k < 3; ++k) tl[k * m + t] = g.triangles(k, t) + 1.0;
    }
    if (layout.zero_index) tl[4] = 0.0;
    if (layout.fractional_index) tl[4] = 1.5;
    write_variable(mat, "tl", tl, m, 3);
  }
  write_variable(mat, "texMU", std::vector<double>(n3, 51.0), n3, 1);
  Mat_Close(mat);
}

TEST(Bfm2009Loader, RoundTripsAFileWrittenInItsLayout) {
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "01_MorphableModel.mat").string();
  write_bfm2009(path, {});
  test::write_text(dir / "01_MorphableModel.landmarks.json", test::sidecar_json());
  const FaceModel m = load_face_model(path);
  const test::GridMesh g = test::grid_mesh();
  ASSERT_EQ(m.vertex_count(), 100);
  EXPECT_LT((m.mean - g.vertices).cwiseAbs().maxCoeff(), 1e-6f);
  EXPECT_EQ(m.triangles, g.triangles);  // 1-based on disk, 0-based in memory
  ASSERT_TRUE(m.identity.has_value());
  EXPECT_FLOAT_EQ(m.identity->variance[0], 9.0f);  // shapeEV is a standard deviation
  EXPECT_FLOAT_EQ(m.identity->variance[1], 0.25f);
  const Eigen::Matrix3Xf s = m.shape(Eigen::Vector2f(1.0f, 2.0f));
  EXPECT_FLOAT_EQ(s(0, 1) - g.vertices(0, 1), 3.0f);
  EXPECT_FLOAT_EQ(s(2, 1) - g.vertices(2, 1), 1.0f);
  ASSERT_TRUE(m.color.has_value());
  EXPECT_FLOAT_EQ((*m.color)(0, 0), 0.2f);  // 51 / 255
}

TEST(Bfm2009Loader, BadFilesNameTheFileAndTheField) {
  const auto dir = test::scratch_dir();
  test::write_text(dir / "landmarks.json", test::sidecar_json());
  const std::string no_tl = (dir / "no_tl.mat").string();
  write_bfm2009(no_tl, {false});
  EXPECT_EQ(test::load_error(no_tl), no_tl + ": missing variable 'tl'");

  const std::string zero = (dir / "zero.mat").string();
  write_bfm2009(zero, {true, true});
  EXPECT_NE(
      test::load_error(zero).find("'tl' holds a vertex index outside [1, 100] (it is 1-based)"),
      std::string::npos)
      << test::load_error(zero);

  // Was truncated to vertex 1 by the cast to int.
  const std::string fraction = (dir / "fraction.mat").string();
  write_bfm2009(fraction, {true, false, 0, true});
  EXPECT_EQ(test::load_error(fraction), fraction + ": 'tl' holds a vertex index that is not a whole number");

  const std::string pc = (dir / "pc.mat").string();
  write_bfm2009(pc, {true, false, 3});
  // Refused from its declared size, before its values are read.
  EXPECT_EQ(test::load_error(pc),
            pc + ": 'shapePC' is 297x2 and 'shapeEV' is 2x1, expected 300xK and Kx1");

  const std::string text = (dir / "text.mat").string();
  test::write_text(text, "MATLAB? no");
  EXPECT_NE(test::load_error(text).find("text.mat: not a MATLAB .mat file"), std::string::npos)
      << test::load_error(text);
}

}  // namespace
}  // namespace shr
