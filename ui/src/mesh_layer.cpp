#include "shr/ui/mesh_layer.h"

#include <vector>

#include "shr/model/software_renderer.h"
#include "shr/ui/gl_helpers.h"

namespace shr::ui {

MeshLayer::MeshLayer() {
  glGenBuffers(1, &wire_vbo_);
  glGenBuffers(1, &wire_ibo_);
  glGenBuffers(1, &surface_vbo_);
  glGenBuffers(1, &surface_ibo_);
  wire_vao_ = gl::make_2d_vao(wire_vbo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, wire_ibo_);
  // x, y (image pixels), depth, normal: 6 floats a vertex.
  surface_vao_ = gl::new_vao(surface_vbo_);
  const auto attribute = [](GLuint index, GLint size, size_t offset) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(offset * sizeof(float)));
  };
  attribute(0, 2, 0);
  attribute(1, 1, 2);
  attribute(2, 3, 3);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, surface_ibo_);
  glBindVertexArray(0);
}

MeshLayer::~MeshLayer() {
  const GLuint buffers[] = {wire_vbo_, wire_ibo_, surface_vbo_, surface_ibo_};
  glDeleteBuffers(4, buffers);
  const GLuint arrays[] = {wire_vao_, surface_vao_};
  glDeleteVertexArrays(2, arrays);
}

void MeshLayer::clear() {
  vertices_.resize(3, 0);
  triangles_.resize(3, 0);
  wireframe_ = Wireframe();
  posed_ = false;
  edge_count_ = 0;
}

void MeshLayer::set_shape(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xi& triangles) {
  vertices_ = vertices;
  triangles_ = triangles;
  wireframe_ = Wireframe(triangles, front_winding(vertices, triangles));
  posed_ = false;
  edge_count_ = 0;
  glBindVertexArray(surface_vao_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles.size() * sizeof(int)),
               triangles.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
}

void MeshLayer::set_pose(const WeakPerspective* pose) {
  posed_ = pose != nullptr && vertices_.cols() > 0;
  if (!posed_) return;
  const Eigen::Matrix2Xf image = pose->project(vertices_);
  const std::vector<uint32_t> edges = wireframe_.visible_edges(image);
  edge_count_ = static_cast<int>(edges.size());
  gl::upload_buffer(wire_vbo_, image.data(), static_cast<size_t>(image.size()) * sizeof(float));
  glBindVertexArray(wire_vao_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(edges.size() * sizeof(uint32_t)),
               edges.data(), GL_DYNAMIC_DRAW);
  glBindVertexArray(0);

  const Eigen::RowVectorXf depth = pose->depth(vertices_);
  const Eigen::Matrix3Xf normals = camera_normals(pose->rotation * vertices_, triangles_);
  Eigen::Matrix<float, 6, Eigen::Dynamic> surface(6, vertices_.cols());
  surface << image, depth, normals;
  depth_range_ = {depth.maxCoeff(), depth.minCoeff()};
  gl::upload_buffer(surface_vbo_, surface.data(), static_cast<size_t>(surface.size()) * sizeof(float));
}

void MeshLayer::draw_surface(const MeshPrograms& p, const MeshLook& look,
                             const Eigen::Matrix3f& to_ndc) const {
  if (shown() && look.shaded && triangles_.cols() > 0) {
    const RenderOptions lighting;  // the software renderer's light and ambient
    const Eigen::Vector3f light = lighting.light.normalized();
    glUseProgram(p.shaded);
    gl::set_matrix(p.shaded, "u_image_to_ndc", to_ndc);
    glUniform2f(glGetUniformLocation(p.shaded, "u_depth_range"), depth_range_[0], depth_range_[1]);
    glUniform3f(glGetUniformLocation(p.shaded, "u_albedo"), look.albedo[0], look.albedo[1], look.albedo[2]);
    glUniform3f(glGetUniformLocation(p.shaded, "u_light"), light.x(), light.y(), light.z());
    glUniform1f(glGetUniformLocation(p.shaded, "u_ambient"), lighting.ambient);
    glUniform1f(glGetUniformLocation(p.shaded, "u_opacity"), look.shaded_opacity);
    glBindVertexArray(surface_vao_);
    const auto count = static_cast<GLsizei>(triangles_.size());
    // One pass, depth-tested, each fragment replacing what is under it (premultiplied, with
    // its opacity as coverage): the nearest surface is what stays, so at an opacity below 1
    // the face's far side never shows through its near side. (A depth prepass does the same
    // at twice the cost: 8 ms a pass of the ICT head at 1280x800 on llvmpipe.) The surface
    // is the first thing a mesh cache holds, so there is nothing under it to blend with.
    GLint blend[4];
    glGetIntegerv(GL_BLEND_SRC_RGB, &blend[0]);
    glGetIntegerv(GL_BLEND_DST_RGB, &blend[1]);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &blend[2]);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &blend[3]);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ZERO, GL_ONE, GL_ZERO);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_LESS);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
    glBlendFuncSeparate(static_cast<GLenum>(blend[0]), static_cast<GLenum>(blend[1]),
                        static_cast<GLenum>(blend[2]), static_cast<GLenum>(blend[3]));
    glDisable(GL_DEPTH_TEST);
    glBindVertexArray(0);
  }
}

void MeshLayer::draw_wireframe(const MeshPrograms& p, const MeshLook& look,
                               const Eigen::Matrix3f& to_ndc) const {
  if (shown() && look.wireframe && edge_count_ > 0) {
    glUseProgram(p.lines);
    gl::set_matrix(p.lines, "u_image_to_ndc", to_ndc);
    const auto& c = look.wire_color;
    glUniform4f(glGetUniformLocation(p.lines, "u_color"), c[0], c[1], c[2], look.wire_opacity);
    glBindVertexArray(wire_vao_);
    glDrawElements(GL_LINES, edge_count_, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
  }
}

}  // namespace shr::ui
