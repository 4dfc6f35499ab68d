// Writing a triangle mesh to a file others open (MeshLab, Blender, glTF viewers) through
// assimp's exporter: any format the installed assimp writes, named by its format id ("obj",
// "ply", "stl", "glb2", ...). Vertices are written as given, in the caller's frame.
//
// How formats keep the vertices: PLY, STL and glTF store them in the given order; assimp's OBJ
// writer merges vertices at the same position and numbers them in the order the triangles
// first use them (vertices no triangle uses are dropped), so an OBJ's vertex ids need not be
// the mesh's. The triangles keep their order and corners everywhere.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace shr {

// The format ids the installed assimp can write (Assimp::Exporter's), in its order.
std::vector<std::string> mesh_export_formats();

// The file extension (without a dot) assimp gives `format`; throws std::invalid_argument
// naming the format and listing the known ones when it is not one of them.
std::string mesh_export_extension(const std::string& format);

// Writes `vertices` (3 x N) and `triangles` (3 x M, 0-based ids) to `path` in `format`.
// Throws std::invalid_argument on an unknown format, an empty mesh, a triangle id out of
// range or a non-finite vertex; std::runtime_error naming the file (and assimp's reason) when
// it cannot be written.
void export_mesh(const std::string& path, const std::string& format,
                 const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xi& triangles);

}  // namespace shr
