#include "shr/ui/overlay_renderer.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "shader_sources.h"

namespace shr::ui {

namespace {

GLuint compile(GLenum type, const char* source, const char* name) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("shader ") + name + " does not compile: " + log);
  }
  return shader;
}

GLuint link(const char* vertex, const char* fragment, const char* name) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex, name);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, name);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    throw std::runtime_error(std::string("shader program ") + name + " does not link: " + log);
  }
  return program;
}

// Image pixels -> normalised device coordinates for the current framebuffer.
Eigen::Matrix3f image_to_ndc(const cv::Size& image, const ViewState& view, int w, int h) {
  Eigen::Matrix3f to_ndc;
  to_ndc << 2.0f / w, 0, -1, 0, -2.0f / h, 1, 0, 0, 1;
  return to_ndc * image_to_framebuffer(image, view, w, h);
}

void set_transform(GLuint program, const Eigen::Matrix3f& m) {
  glUniformMatrix3fv(glGetUniformLocation(program, "u_image_to_ndc"), 1, GL_FALSE, m.data());
}

// Each mesh edge once (triangles share edges), as GL_LINES indices.
std::vector<GLuint> unique_edges(const Eigen::Matrix3Xi& triangles) {
  std::set<std::pair<int, int>> edges;
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(k, t), b = triangles((k + 1) % 3, t);
      edges.emplace(std::min(a, b), std::max(a, b));
    }
  }
  std::vector<GLuint> indices;
  indices.reserve(2 * edges.size());
  for (const auto& [a, b] : edges) {
    indices.push_back(static_cast<GLuint>(a));
    indices.push_back(static_cast<GLuint>(b));
  }
  return indices;
}

struct Marker {
  float x, y, r, g, b, a, size, ring;
};

void add_markers(std::vector<Marker>& out, const Eigen::Matrix2Xf& points,
                 const bool* self_occluded, const std::array<float, 3>& rgb, float size) {
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    out.push_back({points(0, i), points(1, i), rgb[0], rgb[1], rgb[2], 1.0f, size,
                   self_occluded[i] ? 1.0f : 0.0f});
  }
}

}  // namespace

OverlayRenderer::OverlayRenderer() {
  image_program_ = link(shaders::image_vert, shaders::image_frag, "image");
  line_program_ = link(shaders::lines_vert, shaders::lines_frag, "lines");
  marker_program_ = link(shaders::markers_vert, shaders::markers_frag, "markers");
  glGenVertexArrays(1, &empty_vao_);
  glGenTextures(1, &texture_);
  glGenVertexArrays(1, &mesh_vao_);
  glGenBuffers(1, &mesh_vbo_);
  glGenBuffers(1, &mesh_ibo_);
  glGenVertexArrays(1, &marker_vao_);
  glGenBuffers(1, &marker_vbo_);

  glBindVertexArray(mesh_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, mesh_vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_ibo_);

  glBindVertexArray(marker_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, marker_vbo_);
  const auto attribute = [](GLuint index, GLint size, size_t offset) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, sizeof(Marker),
                          reinterpret_cast<const void*>(offset));
  };
  attribute(0, 2, offsetof(Marker, x));
  attribute(1, 4, offsetof(Marker, r));
  attribute(2, 2, offsetof(Marker, size));
  glBindVertexArray(0);
}

OverlayRenderer::~OverlayRenderer() {
  glDeleteProgram(image_program_);
  glDeleteProgram(line_program_);
  glDeleteProgram(marker_program_);
  const GLuint buffers[] = {mesh_vbo_, mesh_ibo_, marker_vbo_};
  glDeleteBuffers(3, buffers);
  const GLuint arrays[] = {empty_vao_, mesh_vao_, marker_vao_};
  glDeleteVertexArrays(3, arrays);
  glDeleteTextures(1, &texture_);
}

void OverlayRenderer::upload(const Scene& scene) {
  image_size_ = scene.image.size();
  const cv::Mat rgb = scene.image.isContinuous() ? scene.image : scene.image.clone();
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, rgb.cols, rgb.rows, 0, GL_RGB, GL_UNSIGNED_BYTE,
               rgb.data);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);  // zoomed pixels stay sharp
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

  const Eigen::Matrix2Xf& v = scene.projected.vertices;
  const std::vector<GLuint> edges = unique_edges(scene.triangles);
  edge_index_count_ = static_cast<GLsizei>(edges.size());
  glBindVertexArray(mesh_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, mesh_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(),
               GL_DYNAMIC_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(edges.size() * sizeof(GLuint)),
               edges.data(), GL_DYNAMIC_DRAW);

  std::vector<Marker> markers;
  add_markers(markers, scene.projected.nfps, scene.projected.nfp_self_occluded.data(), kNfpColor,
              0.85f);
  add_markers(markers, scene.projected.fps, scene.projected.fp_self_occluded.data(), kFpColor,
              1.0f);
  nfp_count_ = static_cast<GLint>(scene.projected.nfps.cols());
  fp_count_ = static_cast<GLint>(scene.projected.fps.cols());
  glBindBuffer(GL_ARRAY_BUFFER, marker_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(markers.size() * sizeof(Marker)),
               markers.data(), GL_DYNAMIC_DRAW);
  glBindVertexArray(0);
}

void OverlayRenderer::draw(const ViewState& view, int w, int h) const {
  if (image_size_.empty()) return;
  const Eigen::Matrix3f m = image_to_ndc(image_size_, view, w, h);
  glViewport(0, 0, w, h);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_DEPTH_TEST);

  if (view.show_image) {
    glUseProgram(image_program_);
    set_transform(image_program_, m);
    glUniform2f(glGetUniformLocation(image_program_, "u_image_size"),
                static_cast<float>(image_size_.width), static_cast<float>(image_size_.height));
    glUniform1f(glGetUniformLocation(image_program_, "u_opacity"), view.image_opacity);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glUniform1i(glGetUniformLocation(image_program_, "u_image"), 0);
    glBindVertexArray(empty_vao_);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
  if (view.show_mesh) {
    glUseProgram(line_program_);
    set_transform(line_program_, m);
    glUniform4f(glGetUniformLocation(line_program_, "u_color"), kMeshColor[0], kMeshColor[1],
                kMeshColor[2], view.mesh_opacity);
    glBindVertexArray(mesh_vao_);
    glDrawElements(GL_LINES, edge_index_count_, GL_UNSIGNED_INT, nullptr);
  }
  if (view.show_nfps || view.show_fps) {
    glEnable(GL_PROGRAM_POINT_SIZE);
    glUseProgram(marker_program_);
    set_transform(marker_program_, m);
    glUniform1f(glGetUniformLocation(marker_program_, "u_point_size"), view.marker_size);
    glBindVertexArray(marker_vao_);
    if (view.show_nfps) glDrawArrays(GL_POINTS, 0, nfp_count_);
    if (view.show_fps) glDrawArrays(GL_POINTS, nfp_count_, fp_count_);
  }
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace shr::ui
