// The small OpenGL 3.3 chores every drawing class of the viewer shares: shader programs,
// uniforms, buffers, vertex arrays and textures.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "shr/ui/gl.h"

namespace shr::ui::gl {

// Compiles and links a program; throws std::runtime_error with the driver's log, naming it.
GLuint link_program(const char* vertex_source, const char* fragment_source, const char* name);
void set_matrix(GLuint program, const char* name, const Eigen::Matrix3f& m);

// A new vertex array reading `vbo`, left bound.
GLuint new_vao(GLuint vbo);
// One attribute of 2 floats a vertex (image pixels), left bound.
GLuint make_2d_vao(GLuint vbo);
void upload_buffer(GLuint vbo, const void* data, size_t bytes);
// RGB or RGBA 8-bit pixels; zoomed pixels stay sharp.
void upload_texture(GLuint texture, const cv::Mat& pixels, GLenum format, GLenum min_filter);

// The unit square onto a grid of `size` pixels whose centres sit at integer coordinates.
Eigen::Matrix3f unit_to_pixels(const cv::Size& size);

}  // namespace shr::ui::gl
