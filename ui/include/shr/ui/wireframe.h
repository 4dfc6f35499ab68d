// The mesh's wireframe as the viewer draws it: each edge once, and of those only the edges
// of triangles that face the camera at the pose drawn (hidden-line removal by back-face
// culling). Besides clearing the picture, culling halves the lines of a turned face, the
// costliest thing a software renderer draws here.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace shr::ui {

// +1 when the mesh's triangles wind counter-clockwise seen from +z (towards the camera at the
// frontal pose) on the whole, -1 when clockwise: which of a projected triangle's windings is
// its front.
float front_winding(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xi& triangles);

class Wireframe {
 public:
  Wireframe() = default;
  Wireframe(const Eigen::Matrix3Xi& triangles, float front_winding);

  int edge_count() const { return static_cast<int>(edges_.size()); }
  // GL_LINES vertex indices of the edges with at least one triangle facing the camera, for
  // the mesh projected into the image (pixels, y down, as weak_perspective.h projects).
  std::vector<uint32_t> visible_edges(const Eigen::Matrix2Xf& projected) const;

 private:
  Eigen::Matrix3Xi triangles_;
  float winding_ = 1.0f;
  std::vector<std::array<int, 2>> edges_;  // vertex pairs
  std::vector<std::array<int, 2>> faces_;  // their triangles (-1: a border edge's missing one)
};

}  // namespace shr::ui
