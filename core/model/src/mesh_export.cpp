#include "shr/model/mesh_export.h"

#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <memory>
#include <stdexcept>

namespace shr {

namespace {

const aiExportFormatDesc* find_format(const Assimp::Exporter& exporter, const std::string& format) {
  for (size_t i = 0; i < exporter.GetExportFormatCount(); ++i) {
    const aiExportFormatDesc* d = exporter.GetExportFormatDescription(i);
    if (format == d->id) return d;
  }
  std::string known;
  for (const std::string& f : mesh_export_formats()) known += (known.empty() ? "" : ", ") + f;
  throw std::invalid_argument("mesh format '" + format + "' is not one assimp writes (" + known + ")");
}

void check_mesh(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xi& triangles) {
  if (vertices.cols() == 0 || triangles.cols() == 0)
    throw std::invalid_argument("mesh export: the mesh has no vertex or no triangle");
  if (!vertices.allFinite()) throw std::invalid_argument("mesh export: a vertex is not finite");
  if (triangles.minCoeff() < 0 || triangles.maxCoeff() >= vertices.cols())
    throw std::invalid_argument("mesh export: a triangle refers to a vertex out of range");
}

// One mesh under the root node, with the one (default) material exporters expect. The
// aiScene's destructor frees the arrays, nodes and materials it holds (new[] / new).
std::unique_ptr<aiScene> scene_of(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xi& triangles) {
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode("registered_face");
  scene->mRootNode->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial*[1]{new aiMaterial()};
  auto* mesh = new aiMesh();
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh*[1]{mesh};
  mesh->mMaterialIndex = 0;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = static_cast<unsigned>(vertices.cols());
  mesh->mVertices = new aiVector3D[mesh->mNumVertices];
  for (unsigned i = 0; i < mesh->mNumVertices; ++i)
    mesh->mVertices[i] = aiVector3D(vertices(0, i), vertices(1, i), vertices(2, i));
  mesh->mNumFaces = static_cast<unsigned>(triangles.cols());
  mesh->mFaces = new aiFace[mesh->mNumFaces];
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    aiFace& face = mesh->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (int c = 0; c < 3; ++c) face.mIndices[c] = static_cast<unsigned>(triangles(c, f));
  }
  return scene;
}

}  // namespace

std::vector<std::string> mesh_export_formats() {
  const Assimp::Exporter exporter;
  std::vector<std::string> ids;
  for (size_t i = 0; i < exporter.GetExportFormatCount(); ++i)
    ids.emplace_back(exporter.GetExportFormatDescription(i)->id);
  return ids;
}

std::string mesh_export_extension(const std::string& format) {
  const Assimp::Exporter exporter;
  return find_format(exporter, format)->fileExtension;
}

void export_mesh(const std::string& path, const std::string& format,
                 const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xi& triangles) {
  Assimp::Exporter exporter;
  find_format(exporter, format);
  check_mesh(vertices, triangles);
  const std::unique_ptr<aiScene> scene = scene_of(vertices, triangles);
  // No post-processing: the vertices and triangles go out as given.
  if (exporter.Export(scene.get(), format, path, 0u) != AI_SUCCESS)
    throw std::runtime_error(path + ": cannot write the mesh (" + exporter.GetErrorString() + ")");
}

}  // namespace shr
