#include <gtest/gtest.h>

#include "shr/model/face_model_io.h"
#include "test_support.h"

namespace shr {
namespace {

std::string grid_obj() {
  const test::GridMesh g = test::grid_mesh();
  std::string obj = "# a 10x10 grid\n";
  for (Eigen::Index i = 0; i < g.vertices.cols(); ++i) {
    obj += "v " + std::to_string(g.vertices(0, i)) + " " + std::to_string(g.vertices(1, i)) + " " +
           std::to_string(g.vertices(2, i)) + "\n";
  }
  for (Eigen::Index t = 0; t < g.triangles.cols(); ++t) {
    obj += "f " + std::to_string(g.triangles(0, t) + 1) + " " +
           std::to_string(g.triangles(1, t) + 1) + " " + std::to_string(g.triangles(2, t) + 1) +
           "\n";
  }
  return obj;
}

TEST(MeshLoader, ReadsAnObjWithItsSidecarAndUnits) {
  const auto dir = test::scratch_dir();
  test::write_text(dir / "grid.obj", grid_obj());
  test::write_text(dir / "grid.landmarks.json", test::sidecar_json(10, ", \"units\": \"cm\""));
  const FaceModel m = load_face_model((dir / "grid.obj").string());
  const test::GridMesh g = test::grid_mesh();
  ASSERT_EQ(m.vertex_count(), 100);
  EXPECT_EQ(m.triangle_count(), 162);
  EXPECT_LT((m.mean - 10.0f * g.vertices).cwiseAbs().maxCoeff(), 1e-3f);  // cm -> mm
  EXPECT_EQ(m.landmarks.fp[kChinFp], std::vector<int>{18});               // iBUG 9 -> vertex 10 + 8
  EXPECT_FALSE(m.identity.has_value());
}

TEST(MeshLoader, ExplicitSidecarWins) {
  const auto dir = test::scratch_dir();
  test::write_text(dir / "grid.obj", grid_obj());
  test::write_text(dir / "other.json", test::sidecar_json(20));
  const FaceModel m = load_face_model((dir / "grid.obj").string(), (dir / "other.json").string());
  EXPECT_EQ(m.landmarks.fp[kChinFp], std::vector<int>{28});
  EXPECT_LT((m.mean - test::grid_mesh().vertices).cwiseAbs().maxCoeff(), 1e-3f);  // mm
}

TEST(MeshLoader, BadInputsNameTheFileAndTheProblem) {
  const auto dir = test::scratch_dir();
  const std::string obj = (dir / "grid.obj").string();
  test::write_text(obj, grid_obj());
  EXPECT_NE(test::load_error(obj).find("no landmark file"), std::string::npos)
      << test::load_error(obj);

  const std::string bad_json = (dir / "bad.json").string();
  test::write_text(bad_json, "{\"ibug68\": [1, 2,");
  EXPECT_NE(test::load_error(obj, bad_json).find("bad.json: not valid JSON"), std::string::npos);

  const std::string short_list = (dir / "short.json").string();
  test::write_text(short_list, "{\"ibug68\": [1, 2, 3]}");
  EXPECT_NE(test::load_error(obj, short_list).find("'ibug68' has 3 entries, expected 68"),
            std::string::npos);

  const std::string out_of_range = (dir / "range.json").string();
  test::write_text(out_of_range, test::sidecar_json(40));  // ids up to 107 on 100 vertices
  EXPECT_NE(test::load_error(obj, out_of_range).find("outside [0, 100)"), std::string::npos)
      << test::load_error(obj, out_of_range);

  const std::string units = (dir / "units.json").string();
  test::write_text(units, test::sidecar_json(0, ", \"units\": \"inch\""));
  EXPECT_NE(test::load_error(obj, units).find("'units'"), std::string::npos);

  const std::string garbage = (dir / "garbage.ply").string();
  test::write_text(garbage, "ply\nthis is not a mesh\n");
  EXPECT_NE(test::load_error(garbage, units).find("assimp cannot read it"), std::string::npos)
      << test::load_error(garbage, units);

  EXPECT_NE(test::load_error((dir / "missing.obj").string()).find("no such file"),
            std::string::npos);
}

}  // namespace
}  // namespace shr
