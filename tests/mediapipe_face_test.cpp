#include "shr/model/mediapipe_face.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <utility>

#include "test_support.h"

namespace shr {
namespace {

// Protocol-buffer wire encoding, enough to write a GeometryPipelineMetadata by hand.
std::string varint(uint64_t v) {
  std::string s;
  do {
    uint8_t byte = v & 0x7f;
    v >>= 7;
    s.push_back(static_cast<char>(byte | (v ? 0x80 : 0)));
  } while (v);
  return s;
}
std::string tag(int field, int wire) { return varint(static_cast<uint64_t>(field) << 3 | wire); }
std::string fixed32(float f) {
  std::string s(4, '\0');
  std::memcpy(s.data(), &f, 4);
  return s;
}
std::string bytes_field(int field, const std::string& payload) {
  return tag(field, 2) + varint(payload.size()) + payload;
}

// Three vertices (x y z u v), one triangle; `packed` picks either repeated-field encoding.
std::string metadata(bool packed) {
  const float v[15] = {0, 0, 1, 0, 0, 2, 0, 1, 1, 0, 0, 3, 1, 0, 1};
  std::string mesh = tag(1, 0) + varint(0) + tag(2, 0) + varint(0);
  std::string floats, ints;
  for (float f : v) floats += fixed32(f);
  for (int i : {0, 1, 2}) ints += varint(i);
  if (packed) {
    mesh += bytes_field(3, floats) + bytes_field(4, ints);
  } else {
    for (float f : v) mesh += tag(3, 5) + fixed32(f);
    for (int i : {0, 1, 2}) mesh += tag(4, 0) + varint(i);
  }
  // field 2 (a procrustes basis entry) before the mesh, to be skipped
  return bytes_field(2, tag(1, 0) + varint(4)) + bytes_field(1, mesh) + tag(3, 0) + varint(1);
}

// A package folder as npm installs it: the loader script's metadata names the byte range.
void write_package(const std::filesystem::path& dir, const std::string& blob,
                   size_t claimed_end = 0) {
  const std::string prefix(17, 'x');  // another packed file before ours
  test::write_text(dir / "face_mesh_solution_packed_assets.data", prefix + blob);
  const size_t end = claimed_end ? claimed_end : prefix.size() + blob.size();
  test::write_text(dir / "face_mesh_solution_packed_assets_loader.js",
                   "loadPackage({\"files\": [{\"filename\": \"/a.tflite\", \"start\": 0, \"end\": "
                   "17, \"audio\": 0}, {\"filename\": \"/third_party/mediapipe/modules/"
                   "face_geometry/data/geometry_pipeline_metadata_landmarks.binarypb\", "
                   "\"start\": 17, \"end\": " +
                       std::to_string(end) + ", \"audio\": 0}]})");
}

std::string error_of(const std::filesystem::path& dir) {
  return test::error_message([&] { read_mediapipe_mesh(dir.string()); });
}

TEST(MediaPipeFace, DecodesPackedAndUnpackedMeshes) {
  for (bool packed : {true, false}) {
    const auto dir = test::scratch_dir();
    write_package(dir, metadata(packed));
    const MediaPipeMesh mesh = read_mediapipe_mesh(dir.string());
    ASSERT_EQ(mesh.vertices.size(), 15u) << "packed " << packed;
    EXPECT_FLOAT_EQ(mesh.vertices[5], 2.0f);
    EXPECT_FLOAT_EQ(mesh.vertices[11], 3.0f);
    EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
  }
}

TEST(MediaPipeFace, CorruptPackagesNameTheFile) {
  const auto dir = test::scratch_dir();
  const std::string blob = metadata(true);
  write_package(dir, blob.substr(0, blob.size() - 9));  // cut inside the mesh
  EXPECT_NE(error_of(dir).find("corrupt protocol buffer"), std::string::npos) << error_of(dir);
  write_package(dir, blob, 100000);
  EXPECT_NE(error_of(dir).find("shorter than the loader says"), std::string::npos);
  test::write_text(dir / "face_mesh_solution_packed_assets_loader.js", "loadPackage({})");
  EXPECT_NE(error_of(dir).find("lists no geometry_pipeline_metadata_landmarks.binarypb"),
            std::string::npos);
  std::filesystem::remove(dir / "face_mesh_solution_packed_assets_loader.js");
  EXPECT_NE(error_of(dir).find("cannot open"), std::string::npos);
}

// Points every search path at an empty folder for the scope of a test.
class ScopedEnvironment {
 public:
  explicit ScopedEnvironment(const std::string& value) {
    for (const char* name : {"SHR_MEDIAPIPE_DIR", "SHR_DEPS_DIR", "XDG_CACHE_HOME", "HOME"}) {
      const char* old = std::getenv(name);
      saved_.emplace_back(name, old ? std::optional<std::string>(old) : std::nullopt);
      setenv(name, value.c_str(), 1);
    }
  }
  ~ScopedEnvironment() {
    for (const auto& [name, value] : saved_) {
      if (value) {
        setenv(name.c_str(), value->c_str(), 1);
      } else {
        unsetenv(name.c_str());
      }
    }
  }

 private:
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

TEST(MediaPipeFace, MissingPackageSaysHowToInstallIt) {
  const auto dir = test::scratch_dir();
  ScopedEnvironment env(dir.string());
  try {
    load_default_face();
    FAIL() << "loaded a default face from an empty folder";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("@mediapipe/face_mesh@0.4.1657299874"), std::string::npos) << what;
    EXPECT_NE(what.find("scripts/setup.sh"), std::string::npos) << what;
    EXPECT_NE(what.find("npm install"), std::string::npos) << what;
    EXPECT_NE(what.find(dir.string()), std::string::npos) << what;
  }
}

TEST(MediaPipeFace, DefaultModelIsTheCanonicalMeshInMillimetres) {
  const auto model = test::default_model();
  SHR_SKIP_WITHOUT(model, "the default model (npm package)");
  EXPECT_EQ(model->vertex_count(), 468);
  EXPECT_EQ(model->triangle_count(), 898);
  // The eye's outer corners (iBUG 37, 46: MediaPipe vertices 33, 263) are 8.9 cm apart.
  const Eigen::Matrix3Xf fp = model->fp_points(model->mean);
  EXPECT_NEAR((fp.col(6) - fp.col(11)).norm(), 89.0f, 0.5f);
  // The nose tip is the most forward FP; the subject's right (FP 6) has x < 0.
  Eigen::Index front = 0;
  fp.row(2).maxCoeff(&front);
  EXPECT_EQ(front, kNoseTipFp);
  EXPECT_LT(fp(0, 6), 0.0f);
}

TEST(MediaPipeFace, IbugTableIsMirrorSymmetric) {
  const auto model = test::default_model();
  SHR_SKIP_WITHOUT(model, "the default model (npm package)");
  // 300-W mirror pairs (1-based, the subject's right first); the canonical mesh is
  // symmetric about x = 0.
  const std::vector<std::pair<int, int>> pairs{
      {1, 17},  {2, 16},  {3, 15},  {4, 14},  {5, 13},  {6, 12},  {7, 11},  {8, 10},
      {18, 27}, {19, 26}, {20, 25}, {21, 24}, {22, 23}, {32, 36}, {33, 35}, {37, 46},
      {38, 45}, {39, 44}, {40, 43}, {41, 48}, {42, 47}, {49, 55}, {50, 54}, {51, 53},
      {60, 56}, {59, 57}, {61, 65}, {62, 64}, {68, 66}};
  const auto& ids = model->landmarks.ibug68;
  for (const auto& [a, b] : pairs) {
    const Eigen::Vector3f pa = model->mean.col(ids[a - 1]), pb = model->mean.col(ids[b - 1]);
    EXPECT_LT(pa.x(), 0.0f) << "iBUG " << a << " is on the subject's right";
    EXPECT_LT((pa - Eigen::Vector3f(-pb.x(), pb.y(), pb.z())).norm(), 0.5f)
        << "iBUG " << a << " and " << b;
  }
  for (int mid : {9, 28, 29, 30, 31, 34, 52, 58, 63, 67}) {
    EXPECT_NEAR(model->mean(0, ids[mid - 1]), 0.0f, 0.5f) << "iBUG " << mid;
  }
  // Down the nose ridge and down the midline of the mouth, in order.
  for (int i : {28, 29, 30}) {
    EXPECT_GT(model->mean(1, ids[i - 1]), model->mean(1, ids[i])) << "iBUG " << i;
  }
  EXPECT_GT(model->mean(1, ids[51]), model->mean(1, ids[62]));  // 52 above 63
  EXPECT_GT(model->mean(1, ids[66]), model->mean(1, ids[57]));  // 67 above 58
}

}  // namespace
}  // namespace shr
