// Any mesh assimp can read, as a fixed-shape face model.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <stdexcept>

#include "loader_common.h"
#include "shr/face_model_io.h"

namespace shr {

FaceModel load_mesh(const std::string& path, const std::string& landmarks) {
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
  FaceModel model;
  model.name = "mesh (" + path + ")";
  model.source = path;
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
  detail::finish_model(model, landmarks, true);
  return model;
}

}  // namespace shr
