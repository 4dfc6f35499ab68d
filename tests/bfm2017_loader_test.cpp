#include <gtest/gtest.h>
#include <hdf5.h>

#include <vector>

#include "shr/model/face_model_io.h"
#include "test_support.h"

namespace shr {
namespace {

// Writes an HDF5 file in the BFM2017 layout, with the grid as the mean.
class Bfm2017Writer {
 public:
  explicit Bfm2017Writer(const std::string& path)
      : file_(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)) {}
  ~Bfm2017Writer() { H5Fclose(file_); }

  void group(const char* name) {
    H5Gclose(H5Gcreate2(file_, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  }

  template <typename T>
  void dataset(const char* name, std::vector<hsize_t> dims, const T* data) {
    const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    const hid_t type = std::is_same_v<T, float> ? H5T_NATIVE_FLOAT : H5T_NATIVE_INT;
    const hid_t set = H5Dcreate2(file_, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Dclose(set);
    H5Sclose(space);
  }

 private:
  hid_t file_;
};

struct Layout {
  bool with_basis = true, with_expression = true, with_color = true;
  int bad_triangle = -1;  // an out-of-range index at this position
};

// mean = grid; 2 identity components (unit columns on vertex 0 x and vertex 1 y), 1 expression.
void write_bfm2017(const std::string& path, const Layout& layout) {
  const test::GridMesh g = test::grid_mesh();
  const hsize_t n3 = 3 * g.vertices.cols();
  Bfm2017Writer w(path);
  for (const char* name : {"shape", "shape/model", "shape/representer"}) w.group(name);
  w.dataset("shape/model/mean", {n3}, g.vertices.data());
  std::vector<float> basis(n3 * 2, 0.0f);  // row-major 3N x 2
  basis[0 * 2 + 0] = 1.0f;
  basis[4 * 2 + 1] = 1.0f;
  const float variance[2] = {4.0f, 9.0f};
  if (layout.with_basis) w.dataset("shape/model/pcaBasis", {n3, 2}, basis.data());
  w.dataset("shape/model/pcaVariance", {2}, variance);
  // cells are 3 x M row-major: the transpose of our column-major 3 x M is M x 3 row-major,
  // so write row by row.
  std::vector<int> cells(3 * g.triangles.cols());
  for (Eigen::Index t = 0; t < g.triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k) cells[k * g.triangles.cols() + t] = g.triangles(k, t);
  }
  if (layout.bad_triangle >= 0) cells[layout.bad_triangle] = 5000;
  w.dataset("shape/representer/cells", {3, static_cast<hsize_t>(g.triangles.cols())}, cells.data());
  if (layout.with_expression) {
    w.group("expression");
    w.group("expression/model");
    std::vector<float> zeros(n3, 0.0f), ebasis(n3, 0.0f);
    ebasis[2] = 1.0f;  // vertex 0's z
    const float evar[1] = {0.25f};
    w.dataset("expression/model/mean", {n3}, zeros.data());
    w.dataset("expression/model/pcaBasis", {n3, 1}, ebasis.data());
    w.dataset("expression/model/pcaVariance", {1}, evar);
  }
  if (layout.with_color) {
    w.group("color");
    w.group("color/model");
    std::vector<float> color(n3, 0.5f);
    w.dataset("color/model/mean", {n3}, color.data());
  }
}

TEST(Bfm2017Loader, RoundTripsAFileWrittenInItsLayout) {
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "model2017.h5").string();
  write_bfm2017(path, {});
  test::write_text(dir / "model2017.landmarks.json", test::sidecar_json(5));
  const FaceModel m = load_face_model(path);
  const test::GridMesh g = test::grid_mesh();
  ASSERT_EQ(m.vertex_count(), 100);
  EXPECT_EQ(m.mean, g.vertices);
  EXPECT_EQ(m.triangles, g.triangles);
  ASSERT_TRUE(m.identity && m.expression && m.color);
  EXPECT_EQ(m.identity->size(), 2);
  EXPECT_EQ(m.expression->size(), 1);
  EXPECT_FLOAT_EQ((*m.color)(1, 7), 0.5f);
  const Eigen::Matrix3Xf s = m.shape(Eigen::Vector2f(1.0f, 1.0f), Eigen::VectorXf::Ones(1));
  EXPECT_FLOAT_EQ(s(0, 0) - g.vertices(0, 0), 2.0f);  // sqrt(4)
  EXPECT_FLOAT_EQ(s(1, 1) - g.vertices(1, 1), 3.0f);  // sqrt(9)
  EXPECT_FLOAT_EQ(s(2, 0) - g.vertices(2, 0), 0.5f);  // sqrt(0.25), expression
  EXPECT_EQ(m.landmarks.fp[kNoseTipFp], std::vector<int>{5 + 30});
}

TEST(Bfm2017Loader, ExpressionAndColorAreOptional) {
  const auto dir = test::scratch_dir();
  const std::string path = (dir / "m.h5").string();
  write_bfm2017(path, {true, false, false});
  test::write_text(dir / "landmarks.json", test::sidecar_json());
  const FaceModel m = load_face_model(path);
  EXPECT_FALSE(m.expression.has_value());
  EXPECT_FALSE(m.color.has_value());
}

TEST(Bfm2017Loader, BadFilesNameTheFileAndTheField) {
  const auto dir = test::scratch_dir();
  test::write_text(dir / "landmarks.json", test::sidecar_json());
  const std::string no_basis = (dir / "no_basis.h5").string();
  write_bfm2017(no_basis, {false, true, true});
  EXPECT_EQ(test::load_error(no_basis), no_basis + ": missing dataset 'shape/model/pcaBasis'");

  const std::string bad_cells = (dir / "bad_cells.h5").string();
  write_bfm2017(bad_cells, {true, true, true, 17});
  EXPECT_NE(test::load_error(bad_cells).find("triangle index is outside [0, 100)"),
            std::string::npos)
      << test::load_error(bad_cells);

  const std::string text = (dir / "text.h5").string();
  test::write_text(text, "this is not HDF5");
  EXPECT_EQ(test::load_error(text), text + ": not an HDF5 file");
}

// tests/fuzz/findings/h5-libhdf5-segv makes Debian's libhdf5 1.10.8 read through a NULL
// pointer while a dataset is looked up. Read in a child process, it is an error naming the
// file, and the process goes on.
TEST(Bfm2017Loader, AFileThatCrashesTheHdf5LibraryIsAnErrorNamingIt) {
  const std::string crafted = std::string(SHR_TEST_GOLDEN_DIR) + "/../fuzz/findings/h5-libhdf5-segv";
  const auto dir = test::scratch_dir();
  const std::string sidecar = (dir / "landmarks.json").string();
  test::write_text(sidecar, test::sidecar_json());
  EXPECT_EQ(test::error_message([&] { load_bfm2017(crafted, sidecar); }),
            crafted + ": the HDF5 library crashed reading the file (signal 11, segmentation fault): "
                      "the file is corrupt or not a model");
  const std::string good = (dir / "m.h5").string();
  write_bfm2017(good, {});
  EXPECT_EQ(load_bfm2017(good, sidecar).vertex_count(), 100);
}

TEST(Bfm2017Loader, LoadsTheSharedIctModelUnchanged) {
  const auto path = test::ict_model_path();
  SHR_SKIP_WITHOUT(path, "../shared/models/ict-facekit");
  const FaceModel m = load_face_model(path->string());
  EXPECT_EQ(m.vertex_count(), 11248);
  EXPECT_EQ(m.triangle_count(), 22288);
  ASSERT_TRUE(m.identity && m.expression);
  EXPECT_EQ(m.identity->size(), 60);
  EXPECT_EQ(m.expression->size(), 15);
  ASSERT_EQ(m.expression->names.size(), 15u);
  EXPECT_EQ(m.expression->names.front(), "jawOpen");
  EXPECT_FALSE(m.color.has_value());
  // landmarks.json: iBUG 9 (the chin) is vertex 966 at (0, -75.671, 104.32) mm.
  ASSERT_EQ(m.landmarks.fp[kChinFp], std::vector<int>{966});
  EXPECT_NEAR(m.mean(1, 966), -75.671f, 1e-3f);
  EXPECT_NEAR(m.mean(2, 966), 104.32f, 1e-3f);
  // Basis columns have unit norm, so one standard deviation of component k moves the shape
  // by exactly sqrt(variance_k).
  Eigen::VectorXf alpha = Eigen::VectorXf::Zero(3);
  alpha[2] = 1.0f;
  EXPECT_NEAR((m.shape(alpha) - m.mean).norm(), std::sqrt(m.identity->variance[2]),
              1e-3f * std::sqrt(m.identity->variance[2]));
  // The jaw lines extend the cheek contour candidates behind the frontal contour.
  EXPECT_GT(m.landmarks.nfp[2].size(), 5u);
}

}  // namespace
}  // namespace shr
