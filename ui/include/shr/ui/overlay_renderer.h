// Draws a Scene with OpenGL 3.3 core: the image, the projected mesh as a wireframe, and the
// FP / NFP markers (discs; rings for self-occluded landmarks). It computes nothing of SHR.
#pragma once

#include <array>

#include "shr/ui/gl.h"
#include "shr/ui/scene.h"

namespace shr::ui {

// Marker colours (RGB): FPs yellow and NFPs red, as in the paper's Fig. 3.
inline constexpr std::array<float, 3> kFpColor{1.0f, 0.86f, 0.1f};
inline constexpr std::array<float, 3> kNfpColor{0.95f, 0.22f, 0.2f};
inline constexpr std::array<float, 3> kMeshColor{0.55f, 0.95f, 1.0f};

class OverlayRenderer {
 public:
  // Compiles the shaders of shaders/; needs a current 3.3 core context. Throws
  // std::runtime_error with the driver's log when a shader does not compile or link.
  OverlayRenderer();
  ~OverlayRenderer();
  OverlayRenderer(const OverlayRenderer&) = delete;
  OverlayRenderer& operator=(const OverlayRenderer&) = delete;

  // Uploads what `scene` shows; call again whenever the scene changes.
  void upload(const Scene& scene);

  // Draws the uploaded scene into the current framebuffer (already cleared).
  void draw(const ViewState& view, int framebuffer_width, int framebuffer_height) const;

 private:
  GLuint image_program_ = 0, line_program_ = 0, marker_program_ = 0;
  GLuint empty_vao_ = 0, texture_ = 0;
  GLuint mesh_vao_ = 0, mesh_vbo_ = 0, mesh_ibo_ = 0;
  GLuint marker_vao_ = 0, marker_vbo_ = 0;
  GLsizei edge_index_count_ = 0;
  GLint fp_count_ = 0, nfp_count_ = 0;
  cv::Size image_size_;
};

}  // namespace shr::ui
