// Helpers shared by the tests: scratch folders, the shared data, the default model.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "shr/model/face_model.h"
#include "shr/model/face_model_io.h"
#include "shr/model/mediapipe_face.h"

namespace shr::test {

// A fresh, empty folder under the test output folder, named after the running test.
inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(SHR_TEST_OUTPUT_DIR) /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// ../shared/models/ict-facekit, when this checkout has ../shared beside it.
inline std::optional<std::filesystem::path> ict_model_path() {
  const std::filesystem::path p =
      std::filesystem::path(SHR_TEST_SHARED_DIR) / "models/ict-facekit/ict_face_bfm2017.h5";
  if (std::filesystem::exists(p)) return p;
  return std::nullopt;
}

// The default model, or nullopt when its npm package is not installed (scripts/setup.sh
// installs it, so the README's test command always has it).
inline std::optional<FaceModel> default_model() {
  try {
    return load_default_face();
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The message of the exception that `f` throws, or "(no error)".
template <typename F>
std::string error_message(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

// What load_face_model says about a file it refuses.
inline std::string load_error(const std::string& path, const std::string& landmarks = {}) {
  return error_message([&] { load_face_model(path, landmarks); });
}

// A sidecar mapping the 68 iBUG points onto vertices first + 0..67.
inline std::string sidecar_json(int first = 0, const std::string& extra = "") {
  std::string ids;
  for (int i = 0; i < 68; ++i) ids += (i ? "," : "") + std::to_string(first + i);
  return "{\"ibug68\": [" + ids + "]" + extra + "}";
}

// A 10 x 10 vertex grid, 2 mm apart, bulging towards +z: enough vertices for a sidecar.
struct GridMesh {
  Eigen::Matrix3Xf vertices;
  Eigen::Matrix3Xi triangles;
};

inline GridMesh grid_mesh() {
  constexpr int n = 10;
  GridMesh g;
  g.vertices.resize(3, n * n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const float x = 2.0f * (c - 4.5f), y = 2.0f * (4.5f - r);
      g.vertices.col(r * n + c) << x, y, 20.0f - 0.1f * (x * x + y * y);
    }
  }
  g.triangles.resize(3, 2 * (n - 1) * (n - 1));
  int t = 0;
  for (int r = 0; r + 1 < n; ++r) {
    for (int c = 0; c + 1 < n; ++c) {
      const int a = r * n + c;
      g.triangles.col(t++) << a, a + n, a + 1;
      g.triangles.col(t++) << a + 1, a + n, a + n + 1;
    }
  }
  return g;
}

}  // namespace shr::test

#define SHR_SKIP_WITHOUT(optional_value, what) \
  if (!(optional_value)) GTEST_SKIP() << what << " is not available here"
