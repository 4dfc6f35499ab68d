// Writing a mesh through assimp's exporter (mesh_export.h), read back by the project's own
// mesh loader (face_model_io.h).
#include "shr/model/mesh_export.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "shr/model/face_model_io.h"
#include "test_support.h"

namespace shr {
namespace {

// The grid, posed somewhere in a photo's pixels (as the registered mesh is), with a sidecar
// beside each file so that the loader takes it as a face model.
test::GridMesh posed_grid() {
  test::GridMesh g = test::grid_mesh();
  g.vertices = ((g.vertices * 3.5f).colwise() + Eigen::Vector3f(320.25f, 240.5f, -17.0f)).eval();
  return g;
}

FaceModel export_and_load(const std::string& format, const std::string& file) {
  const auto dir = test::scratch_dir();
  const test::GridMesh g = posed_grid();
  export_mesh((dir / file).string(), format, g.vertices, g.triangles);
  test::write_text(dir / "landmarks.json", test::sidecar_json(10));
  return load_face_model((dir / file).string());
}

TEST(MeshExport, KnowsTheCommonFormats) {
  const std::vector<std::string> formats = mesh_export_formats();
  for (const char* f : {"obj", "ply", "stl", "glb2"})
    EXPECT_NE(std::find(formats.begin(), formats.end(), f), formats.end()) << f;
  EXPECT_EQ(mesh_export_extension("obj"), "obj");
  EXPECT_EQ(mesh_export_extension("glb2"), "glb");
}

TEST(MeshExport, PlyKeepsEveryVertexInOrder) {
  const FaceModel m = export_and_load("ply", "grid.ply");
  const test::GridMesh g = posed_grid();
  ASSERT_EQ(m.vertex_count(), g.vertices.cols());
  ASSERT_EQ(m.triangle_count(), g.triangles.cols());
  EXPECT_LT((m.mean - g.vertices).cwiseAbs().maxCoeff(), 1e-3f);
  EXPECT_EQ(m.triangles, g.triangles);
}

// assimp's OBJ writer numbers vertices in the order the triangles first use them: the same
// vertices and the same triangles, corner by corner, not the same ids.
TEST(MeshExport, ObjKeepsTheVerticesAndEachTrianglesCorners) {
  const FaceModel m = export_and_load("obj", "grid.obj");
  const test::GridMesh g = posed_grid();
  ASSERT_EQ(m.vertex_count(), g.vertices.cols());
  ASSERT_EQ(m.triangle_count(), g.triangles.cols());
  float worst = 0;
  for (Eigen::Index t = 0; t < g.triangles.cols(); ++t)
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, (m.mean.col(m.triangles(c, t)) - g.vertices.col(g.triangles(c, t))).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-3f);
}

TEST(MeshExport, BinaryFormatsWriteAFile) {
  const auto dir = test::scratch_dir();
  const test::GridMesh g = posed_grid();
  for (const char* f : {"stl", "glb2"}) {
    const auto path = dir / ("grid." + mesh_export_extension(f));
    export_mesh(path.string(), f, g.vertices, g.triangles);
    EXPECT_GT(std::filesystem::file_size(path), 162u * 3 * 4) << f;  // at least the corners
  }
}

TEST(MeshExport, BadFormatBadFolderAndBadMeshAreNamed) {
  const test::GridMesh g = posed_grid();
  const std::string unknown = test::error_message([&] { export_mesh("x.nope", "nope", g.vertices, g.triangles); });
  EXPECT_NE(unknown.find("mesh format 'nope' is not one assimp writes ("), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("obj"), std::string::npos) << "lists the known formats: " << unknown;
  EXPECT_NE(test::error_message([&] { mesh_export_extension("nope"); }).find("'nope'"), std::string::npos);
  const std::string folder = test::error_message([&] { export_mesh("/nonexistent/dir/x.obj", "obj", g.vertices, g.triangles); });
  EXPECT_EQ(folder.rfind("/nonexistent/dir/x.obj: cannot write the mesh", 0), 0u) << folder;
  Eigen::Matrix3Xi out_of_range = g.triangles;
  out_of_range(1, 5) = 100;
  EXPECT_NE(test::error_message([&] { export_mesh("x.obj", "obj", g.vertices, out_of_range); }).find("out of range"),
            std::string::npos);
  Eigen::Matrix3Xf nan = g.vertices;
  nan(0, 3) = NAN;
  EXPECT_NE(test::error_message([&] { export_mesh("x.obj", "obj", nan, g.triangles); }).find("not finite"),
            std::string::npos);
}

}  // namespace
}  // namespace shr
