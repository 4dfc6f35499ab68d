// Draws a Scene with OpenGL 3.3 core: the image, a confidence map, the projected mesh as a
// wireframe, the occluders' outlines, the ground-truth landmarks (discs when visible, rings
// when self-occluded, squares when externally occluded), the hypothesis with its SPs, τ's
// samples (coloured by value; a disc where the bit is 1, a ring where it is 0), the sampling
// lines with s3's samples, and the retrieved reference shapes. It computes nothing of SHR.
#pragma once

#include <array>

#include "shr/ui/gl.h"
#include "shr/ui/scene.h"
#include "shr/ui/view_state.h"
#include "shr/ui/wireframe.h"

namespace shr::ui {

// Colours (RGB): FPs yellow and NFPs red, as in the paper's Fig. 3.
inline constexpr std::array<float, 3> kFpColor{1.0f, 0.86f, 0.1f};
inline constexpr std::array<float, 3> kNfpColor{0.95f, 0.22f, 0.2f};
inline constexpr std::array<float, 3> kMeshColor{0.55f, 0.95f, 1.0f};
inline constexpr std::array<float, 3> kOccluderColor{1.0f, 0.3f, 1.0f};
inline constexpr std::array<float, 3> kHypothesisFpColor{1.0f, 1.0f, 1.0f};
inline constexpr std::array<float, 3> kHypothesisNfpColor{1.0f, 0.72f, 0.72f};
inline constexpr std::array<float, 3> kSpColor{0.2f, 0.55f, 1.0f};  // the paper's blue SPs
inline constexpr std::array<float, 3> kSamplingLineColor{0.3f, 1.0f, 0.55f};
inline constexpr std::array<float, 3> kPatternColor{0.8f, 0.8f, 0.85f};
inline constexpr std::array<float, 3> kRetrievedColor{0.75f, 0.75f, 0.75f};
inline constexpr std::array<float, 3> kMedianColor{1.0f, 0.55f, 0.1f};
inline constexpr std::array<float, 3> kUnusedSampleColor{0.45f, 0.45f, 0.45f};

// Marker shapes, as markers.vert reads them.
enum class MarkerShape { Disc = 0, Ring = 1, Square = 2 };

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
  // Uploads the ground truth's landmarks and occluders alone (a correction being dragged).
  void upload_truth(const Sample& sample);
  // Uploads the shaded mesh (RGBA of the image's size; empty: none).
  void upload_shaded(const cv::Mat& rgba);
  // Uploads the map layer (empty values: none); the range is the map's own.
  void upload_map(const MapView& map);
  // Uploads a hypothesis: its mesh replaces the true-pose mesh, its FPs, SPs and the SP's
  // path are drawn over the ground truth. nullptr: none.
  void upload_hypothesis(const HypothesisOverlay* hypothesis);

  // Draws the uploaded scene into the current framebuffer (already cleared). The mesh layer
  // (the wireframe, by far the costliest layer on a software renderer: 33k lines for the ICT
  // model, ~12 ms of llvmpipe a frame, measured; and the shaded mesh under it) is drawn into
  // a texture of the framebuffer's size only when the mesh, its shading, the camera or the
  // size changes, and composited from it in one pass otherwise.
  void draw(const ViewState& view, int framebuffer_width, int framebuffer_height);

 private:
  void draw_quad(GLuint texture, const Eigen::Matrix3f& quad_to_image, float opacity,
                 const Eigen::Matrix3f& to_ndc) const;
  // A range of a vertex array: `first` and `count` vertices (indices when indexed).
  struct Range {
    GLint first = 0;
    GLsizei count = 0;
  };
  void draw_lines(GLuint vao, Range range, bool indexed, const std::array<float, 3>& rgb,
                  float opacity, const Eigen::Matrix3f& to_ndc) const;
  void draw_markers(GLuint vao, Range range, const Layers& layers,
                    const Eigen::Matrix3f& to_ndc) const;
  void set_mesh_positions(const Eigen::Matrix2Xf& vertices);
  void draw_mesh(const Layers& layers, int w, int h, const Eigen::Matrix3f& to_ndc);

  GLuint quad_program_ = 0, line_program_ = 0, marker_program_ = 0;
  GLuint empty_vao_ = 0, image_texture_ = 0, map_texture_ = 0, shaded_texture_ = 0;
  bool has_shaded_ = false;
  GLuint mesh_vao_ = 0, mesh_vbo_ = 0, mesh_ibo_ = 0;
  GLuint occluder_vao_ = 0, occluder_vbo_ = 0;
  GLuint marker_vao_ = 0, marker_vbo_ = 0;
  GLuint hypothesis_vao_ = 0, hypothesis_vbo_ = 0, path_vao_ = 0, path_vbo_ = 0;
  GLuint sample_vao_ = 0, sample_vbo_ = 0, sample_line_vao_ = 0, sample_line_vbo_ = 0;
  GLuint retrieval_vao_ = 0, retrieval_vbo_ = 0;
  Range hypothesis_markers_, path_;
  Range descriptor_samples_, line_samples_;  // in the sample markers
  Range patterns_, sampling_lines_;          // in the sample lines
  Range retrieval_;
  Eigen::Matrix2Xf true_mesh_;  // restored when there is no hypothesis
  Wireframe wireframe_;
  Range edges_, occluder_lines_, landmarks_;
  // The mesh layer's cache (shaded and wireframe): valid for what `cached_` says until the
  // mesh moves or the shading changes.
  struct MeshCacheKey {
    cv::Size size;
    Eigen::Matrix3f to_ndc = Eigen::Matrix3f::Zero();
    bool shaded = false, wireframe = false;
    float shaded_opacity = 0, mesh_opacity = 0;
    bool operator==(const MeshCacheKey& o) const {
      return size == o.size && to_ndc == o.to_ndc && shaded == o.shaded &&
             wireframe == o.wireframe && shaded_opacity == o.shaded_opacity &&
             mesh_opacity == o.mesh_opacity;
    }
  };
  GLuint mesh_cache_fbo_ = 0, mesh_cache_texture_ = 0;
  MeshCacheKey cached_;
  bool mesh_cache_valid_ = false;
  cv::Size image_size_;
  bool has_map_ = false;
  Eigen::Matrix3f map_quad_ = Eigen::Matrix3f::Identity();
};

}  // namespace shr::ui
