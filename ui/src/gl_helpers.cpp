#include "shr/ui/gl_helpers.h"

#include <stdexcept>
#include <string>

namespace shr::ui::gl {

namespace {

// Throws with the driver's log when `object`'s `status` (compile or link) failed.
template <typename GetStatus, typename GetLog, typename Delete>
void check(GLuint object, GLenum status, GetStatus get_status, GetLog get_log, Delete remove,
           const std::string& what) {
  GLint ok = 0;
  get_status(object, status, &ok);
  if (ok) return;
  char log[2048];
  get_log(object, sizeof log, nullptr, log);
  remove(object);
  throw std::runtime_error(what + log);
}

GLuint compile(GLenum type, const char* source, const char* name) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  check(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, glDeleteShader,
        std::string("shader ") + name + " does not compile: ");
  return shader;
}

}  // namespace

GLuint link_program(const char* vertex, const char* fragment, const char* name) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex, name);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, name);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  check(program, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, glDeleteProgram,
        std::string("shader program ") + name + " does not link: ");
  return program;
}

void set_matrix(GLuint program, const char* name, const Eigen::Matrix3f& m) {
  glUniformMatrix3fv(glGetUniformLocation(program, name), 1, GL_FALSE, m.data());
}

GLuint new_vao(GLuint vbo) {
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  return vao;
}

GLuint make_2d_vao(GLuint vbo) {
  const GLuint vao = new_vao(vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  return vao;
}

void upload_buffer(GLuint vbo, const void* data, size_t bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_DYNAMIC_DRAW);
}

void upload_texture(GLuint texture, const cv::Mat& pixels, GLenum format, GLenum min_filter) {
  const cv::Mat p = pixels.isContinuous() ? pixels : pixels.clone();
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, format == GL_RGB ? GL_RGB8 : GL_RGBA8, p.cols, p.rows, 0, format,
               GL_UNSIGNED_BYTE, p.data);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(min_filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

Eigen::Matrix3f unit_to_pixels(const cv::Size& size) {
  Eigen::Matrix3f m;
  m << static_cast<float>(size.width), 0, -0.5f, 0, static_cast<float>(size.height), -0.5f, 0, 0, 1;
  return m;
}

}  // namespace shr::ui::gl
