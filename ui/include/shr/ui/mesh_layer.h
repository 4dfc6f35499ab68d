// A face mesh drawn over the image at a pose: its wireframe (the edges of the triangles that
// face the camera, wireframe.h) and its surface shaded by OpenGL, depth-tested, back faces
// culled as the wireframe culls them, and lit as core's software renderer lights a face. The
// surface's vertices and normals are uploaded once a shape and posed in the vertex shader, so
// a move uploads only the wireframe's projected points and visible edges. The viewer draws the hypothesis's registered mesh,
// the true mesh and a compared hypothesis's mesh each with one of these.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "shr/model/weak_perspective.h"
#include "shr/ui/gl.h"
#include "shr/ui/wireframe.h"

namespace shr::ui {

// How a mesh is drawn this frame.
struct MeshLook {
  bool wireframe = true, shaded = false;
  std::array<float, 3> wire_color{1, 1, 1};
  float wire_opacity = 1, shaded_opacity = 1;
  std::array<float, 3> albedo{0.55f, 0.8f, 0.95f};  // a clay tint, unlike skin
};

// The programs a mesh is drawn with (the overlay renderer's).
struct MeshPrograms {
  GLuint lines = 0, shaded = 0;
};

class MeshLayer {
 public:
  MeshLayer();  // needs a current OpenGL 3.3 context
  ~MeshLayer();
  MeshLayer(const MeshLayer&) = delete;
  MeshLayer& operator=(const MeshLayer&) = delete;

  // The shape drawn (3 x N, model space) and its triangles; no pose yet, so nothing drawn.
  void set_shape(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xi& triangles);
  // The pose it is drawn at; nullptr hides it (a hypothesis with no pose).
  void set_pose(const WeakPerspective* pose);
  void clear();
  bool shown() const { return posed_ && vertices_.cols() > 0; }
  int visible_edge_count() const { return edge_count_; }
  // Where the posed mesh lies in the image (pixels); empty when it is not shown.
  const Eigen::AlignedBox2f& image_bounds() const { return bounds_; }

  // Into the current framebuffer (the surface needs a depth buffer, and replaces what is
  // under it: draw it first). A shaded look's surface draws its own wireframe, where the
  // surface shows (draw_wireframe then draws nothing); an unshaded look's is lines.
  void draw_surface(const MeshPrograms& programs, const MeshLook& look,
                    const Eigen::Matrix3f& to_ndc) const;
  void draw_wireframe(const MeshPrograms& programs, const MeshLook& look,
                      const Eigen::Matrix3f& to_ndc) const;

 private:
  void set_pose_uniforms(GLuint program) const;
  Eigen::Matrix3Xf vertices_;
  Eigen::Matrix3Xi triangles_;
  Wireframe wireframe_;
  float winding_ = 1;  // front_winding of the shape
  float radius_ = 0;   // the largest distance of a vertex from the origin: bounds the depths
  bool posed_ = false;
  WeakPerspective pose_;
  Eigen::AlignedBox2f bounds_;
  int edge_count_ = 0;
  GLuint wire_vbo_ = 0, wire_ibo_ = 0, wire_vao_ = 0;
  GLuint surface_vbo_ = 0, surface_vao_ = 0;
};

}  // namespace shr::ui
