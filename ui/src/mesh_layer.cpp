#include "shr/ui/mesh_layer.h"

#include <vector>

#include "shr/model/software_renderer.h"
#include "shr/ui/gl_helpers.h"

namespace shr::ui {

namespace {

// Which winding in normalised device coordinates is a front face: `winding` is the model's
// (wireframe.h), seen in the image with y down; `to_ndc` may flip it again.
GLenum front_face(float winding, const Eigen::Matrix3f& to_ndc) {
  const float flip = to_ndc.topLeftCorner<2, 2>().determinant() < 0 ? -1.0f : 1.0f;
  return -winding * flip > 0 ? GL_CCW : GL_CW;
}

}  // namespace

MeshLayer::MeshLayer() {
  glGenBuffers(1, &wire_vbo_);
  glGenBuffers(1, &wire_ibo_);
  glGenBuffers(1, &surface_vbo_);
  wire_vao_ = gl::make_2d_vao(wire_vbo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, wire_ibo_);
  // The model-space vertex and its normal: 6 floats a vertex.
  surface_vao_ = gl::new_vao(surface_vbo_);
  const auto attribute = [](GLuint index, GLint size, size_t offset) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(offset * sizeof(float)));
  };
  attribute(0, 3, 0);
  attribute(1, 3, 3);
  glBindVertexArray(0);
}

MeshLayer::~MeshLayer() {
  const GLuint buffers[] = {wire_vbo_, wire_ibo_, surface_vbo_};
  glDeleteBuffers(3, buffers);
  const GLuint arrays[] = {wire_vao_, surface_vao_};
  glDeleteVertexArrays(2, arrays);
}

void MeshLayer::clear() {
  vertices_.resize(3, 0);
  triangles_.resize(3, 0);
  wireframe_ = Wireframe();
  posed_ = false;
  bounds_.setEmpty();
  edge_count_ = 0;
}

void MeshLayer::set_shape(const Eigen::Matrix3Xf& vertices, const Eigen::Matrix3Xi& triangles) {
  vertices_ = vertices;
  triangles_ = triangles;
  winding_ = front_winding(vertices, triangles);
  wireframe_ = Wireframe(triangles, winding_);
  radius_ = vertices.cols() > 0 ? vertices.colwise().norm().maxCoeff() : 0.0f;
  posed_ = false;
  bounds_.setEmpty();
  edge_count_ = 0;
  // A rotation turns area-weighted normals with the mesh, so the model's serve every pose.
  // Each triangle's corners apart, in order (shaded.vert's barycentric coordinates).
  const Eigen::Matrix3Xf normals = camera_normals(vertices, triangles);
  Eigen::Matrix<float, 6, Eigen::Dynamic> corners(6, triangles.size());
  for (Eigen::Index i = 0; i < triangles.size(); ++i) {
    const int v = triangles.data()[i];
    corners.col(i) << vertices.col(v), normals.col(v);
  }
  gl::upload_buffer(surface_vbo_, corners.data(), static_cast<size_t>(corners.size()) * sizeof(float));
}

void MeshLayer::set_pose(const WeakPerspective* pose) {
  posed_ = pose != nullptr && vertices_.cols() > 0;
  bounds_.setEmpty();
  if (!posed_) return;
  pose_ = *pose;
  const Eigen::Matrix2Xf image = pose->project(vertices_);
  bounds_.extend(image.rowwise().minCoeff());
  bounds_.extend(image.rowwise().maxCoeff());
  const std::vector<uint32_t> edges = wireframe_.visible_edges(image);
  edge_count_ = static_cast<int>(edges.size());
  gl::upload_buffer(wire_vbo_, image.data(), static_cast<size_t>(image.size()) * sizeof(float));
  glBindVertexArray(wire_vao_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(edges.size() * sizeof(uint32_t)),
               edges.data(), GL_DYNAMIC_DRAW);
  glBindVertexArray(0);
}

void MeshLayer::set_pose_uniforms(GLuint program) const {
  Eigen::Matrix4f to_image = Eigen::Matrix4f::Identity();
  to_image.topRows<2>() = pose_.matrix();
  to_image.block<1, 3>(2, 0) = pose_.scale * pose_.rotation.row(2);  // WeakPerspective::depth
  glUniformMatrix4fv(glGetUniformLocation(program, "u_model_to_image"), 1, GL_FALSE, to_image.data());
  gl::set_matrix(program, "u_rotation", pose_.rotation);
  // Every depth lies within the shape's radius (scaled) of the origin's.
  const float reach = pose_.scale * radius_;
  glUniform2f(glGetUniformLocation(program, "u_depth_range"), reach, -reach);
}

void MeshLayer::draw_surface(const MeshPrograms& p, const MeshLook& look,
                             const Eigen::Matrix3f& to_ndc) const {
  if (shown() && look.shaded && triangles_.cols() > 0) {
    const RenderOptions lighting;  // the software renderer's light and ambient
    const Eigen::Vector3f light = lighting.light.normalized();
    glUseProgram(p.shaded);
    gl::set_matrix(p.shaded, "u_image_to_ndc", to_ndc);
    set_pose_uniforms(p.shaded);
    glUniform3f(glGetUniformLocation(p.shaded, "u_albedo"), look.albedo[0], look.albedo[1], look.albedo[2]);
    glUniform3f(glGetUniformLocation(p.shaded, "u_light"), light.x(), light.y(), light.z());
    glUniform1f(glGetUniformLocation(p.shaded, "u_ambient"), lighting.ambient);
    glUniform1f(glGetUniformLocation(p.shaded, "u_opacity"), look.shaded_opacity);
    const auto& c = look.wire_color;
    glUniform4f(glGetUniformLocation(p.shaded, "u_wire"), c[0], c[1], c[2],
                look.wireframe ? look.wire_opacity : 0.0f);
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
    // Back faces culled as the wireframe culls them (a front face's projected winding):
    // half the triangles never reach the rasteriser, and none was ever nearest on a closed face.
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(front_face(winding_, to_ndc));
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_LESS);
    glDrawArrays(GL_TRIANGLES, 0, count);
    glBlendFuncSeparate(static_cast<GLenum>(blend[0]), static_cast<GLenum>(blend[1]),
                        static_cast<GLenum>(blend[2]), static_cast<GLenum>(blend[3]));
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(0);
  }
}

void MeshLayer::draw_wireframe(const MeshPrograms& p, const MeshLook& look,
                               const Eigen::Matrix3f& to_ndc) const {
  // Over a shaded surface the surface drew the edges: 30k lines cost llvmpipe more than the
  // surface does (ICT at 1280x800).
  if (shown() && look.wireframe && !look.shaded && edge_count_ > 0) {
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
