// The built-in default face: MediaPipe's canonical face mesh (468 vertices, 898 triangles,
// Apache-2.0), installed through the npm package @mediapipe/face_mesh and decoded here.
//
// The mesh sits in the package's face_mesh_solution_packed_assets.data; the loader script
// beside it (face_mesh_solution_packed_assets_loader.js) gives each packed file's byte range.
// The file we read, geometry_pipeline_metadata_landmarks.binarypb, is a protocol-buffer
// GeometryPipelineMetadata whose field 1 is the canonical Mesh3d: vertex_buffer (field 3,
// x y z u v per vertex, centimetres) and index_buffer (field 4, triangles).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shr/model/face_model.h"

namespace shr {

inline constexpr const char* kMediaPipePackage = "@mediapipe/face_mesh";
inline constexpr const char* kMediaPipeVersion = "0.4.1657299874";  // pinned

// Where the package is looked for, in order: $SHR_MEDIAPIPE_DIR (the package folder itself),
// then node_modules/@mediapipe/face_mesh under $SHR_DEPS_DIR, $XDG_CACHE_HOME/shr-studio and
// ~/.cache/shr-studio (where scripts/setup.sh installs it).
std::vector<std::string> mediapipe_search_paths();

// The decoded canonical mesh, before it becomes a FaceModel.
struct MediaPipeMesh {
  std::vector<float> vertices;    // x y z u v per vertex, centimetres
  std::vector<uint32_t> indices;  // 3 per triangle
};

// Decodes the mesh from the package folder; throws std::runtime_error naming the file and
// what is wrong.
MediaPipeMesh read_mediapipe_mesh(const std::string& package_dir);

// The default FaceModel from a package folder, in millimetres, with the landmark table of
// assets/models/mediapipe_face.landmarks.json.
FaceModel load_mediapipe_face(const std::string& package_dir);

// The default FaceModel from the first search path that has the package. When none has it,
// throws std::runtime_error saying so and how to install it.
FaceModel load_default_face();

}  // namespace shr
