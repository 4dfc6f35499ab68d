// Any mesh assimp can read, as a fixed-shape face model.
//
// The sidecar's vertex ids must mean the file's own vertex order. assimp keeps it for PLY,
// glTF and most formats, but its OBJ importer emits one vertex per face corner in face
// order and drops unused vertices, so OBJ files (a plain "v"/"f" text format) are read here.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "loader_common.h"
#include "shr/model/face_model_io.h"

#include "shr/common/limits.h"

namespace shr {

namespace {

// The "v" and "f" records of an OBJ file; faces with more corners are fanned into triangles.
void read_obj(const std::string& path, FaceModel& model) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (tag == "v") {
      Eigen::Vector3f v;
      if (!(s >> v.x() >> v.y() >> v.z())) throw std::runtime_error(where + "bad vertex");
      if (vertices.size() == limits::kMaxMeshVertices)
        throw std::runtime_error(where + "more than " + std::to_string(limits::kMaxMeshVertices) + " vertices");
      vertices.push_back(v);
    } else if (tag == "f") {
      std::vector<int> corners;
      for (std::string corner; s >> corner;) {
        int index = 0;
        try {
          index = std::stoi(corner);  // "i", "i/t", "i//n" and "i/t/n" all start with i
        } catch (const std::exception&) {
          throw std::runtime_error(where + "bad face corner '" + corner + "'");
        }
        index = index < 0 ? static_cast<int>(vertices.size()) + index : index - 1;
        if (index < 0 || index >= static_cast<int>(vertices.size())) {
          throw std::runtime_error(where + "face refers to a vertex that is not defined yet");
        }
        corners.push_back(index);
      }
      if (corners.size() < 3) throw std::runtime_error(where + "a face needs 3 corners");
      if (triangles.size() + corners.size() - 2 > limits::kMaxMeshTriangles)
        throw std::runtime_error(where + "more than " + std::to_string(limits::kMaxMeshTriangles) + " triangles");
      for (size_t k = 1; k + 1 < corners.size(); ++k) {
        triangles.emplace_back(corners[0], corners[k], corners[k + 1]);
      }
    }
  }
  if (vertices.empty()) throw std::runtime_error(path + ": the file holds no vertex");
  model.mean.resize(3, static_cast<Eigen::Index>(vertices.size()));
  for (size_t i = 0; i < vertices.size(); ++i) {
    model.mean.col(static_cast<Eigen::Index>(i)) = vertices[i];
  }
  model.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (size_t t = 0; t < triangles.size(); ++t) {
    model.triangles.col(static_cast<Eigen::Index>(t)) = triangles[t];
  }
}

void read_with_assimp(const std::string& path, FaceModel& model) {
  Assimp::Importer importer;
  // Keep vertices as stored (no JoinIdenticalVertices): the sidecar's ids refer to them.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  if (!scene || !scene->mRootNode) {
    throw std::runtime_error(path + ": assimp cannot read it (" +
                             std::string(importer.GetErrorString()) + ")");
  }
  if (scene->mNumMeshes == 0 || scene->mMeshes[0]->mNumVertices == 0) {
    throw std::runtime_error(path + ": the file holds no mesh");
  }
  const aiMesh* mesh = scene->mMeshes[0];
  model.mean.resize(3, mesh->mNumVertices);
  for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
    const aiVector3D& v = mesh->mVertices[i];
    model.mean.col(i) << v.x, v.y, v.z;
  }
  model.triangles.resize(3, mesh->mNumFaces);
  Eigen::Index count = 0;
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    const aiFace& face = mesh->mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines left after triangulation
    model.triangles.col(count++) << static_cast<int>(face.mIndices[0]),
        static_cast<int>(face.mIndices[1]), static_cast<int>(face.mIndices[2]);
  }
  model.triangles.conservativeResize(3, count);
  if (mesh->HasVertexColors(0)) {
    model.color.emplace(3, mesh->mNumVertices);
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiColor4D& c = mesh->mColors[0][i];
      model.color->col(i) << c.r, c.g, c.b;
    }
  }
}

}  // namespace

FaceModel load_mesh(const std::string& path, const std::string& landmarks) {
  FaceModel model;
  model.name = "mesh (" + path + ")";
  model.source = path;
  if (detail::lowercase_extension(path) == ".obj") {
    read_obj(path, model);
  } else {
    read_with_assimp(path, model);
  }
  detail::finish_model(model, landmarks, true);
  return model;
}

}  // namespace shr
