// Draws a Scene with OpenGL 3.3 core: the image, a confidence map, the hypothesis's registered
// mesh (wireframe, and shaded by OpenGL) and the true mesh, the occluders' outlines, the face
// box, the ground-truth landmarks (discs when visible, rings
// when self-occluded, squares when externally occluded), the hypothesis with its SPs, τ's
// samples (coloured by value; a disc where the bit is 1, a ring where it is 0), the sampling
// lines with s3's samples, the retrieved reference shapes, and FP-net's detections with the
// visibility decisions; the SP that moved is marked with an arrow. It computes nothing of SHR.
#pragma once

#include <array>
#include <optional>
#include <utility>

#include "shr/ui/gl.h"
#include "shr/ui/mesh_layer.h"
#include "shr/ui/scene.h"
#include "shr/ui/view_state.h"

namespace shr::ui {

// Colours (RGB): FPs yellow and NFPs red, as in the paper's Fig. 3.
inline constexpr std::array<float, 3> kFpColor{1.0f, 0.86f, 0.1f};
inline constexpr std::array<float, 3> kNfpColor{0.95f, 0.22f, 0.2f};
inline constexpr std::array<float, 3> kMeshColor{0.55f, 0.95f, 1.0f};      // the hypothesis's
inline constexpr std::array<float, 3> kTrueMeshColor{1.0f, 0.92f, 0.55f};  // the truth's
inline constexpr std::array<float, 3> kFaceBoxColor{0.35f, 1.0f, 0.35f};
inline constexpr std::array<float, 3> kCompareColor{1.0f, 0.5f, 0.15f};  // the compared hypothesis
inline constexpr std::array<float, 3> kOccluderColor{1.0f, 0.3f, 1.0f};
inline constexpr std::array<float, 3> kHypothesisFpColor{1.0f, 1.0f, 1.0f};
inline constexpr std::array<float, 3> kHypothesisNfpColor{1.0f, 0.72f, 0.72f};
inline constexpr std::array<float, 3> kSpColor{0.2f, 0.55f, 1.0f};  // the paper's blue SPs
inline constexpr std::array<float, 3> kSamplingLineColor{0.3f, 1.0f, 0.55f};
inline constexpr std::array<float, 3> kPatternColor{0.8f, 0.8f, 0.85f};
inline constexpr std::array<float, 3> kRetrievedColor{0.75f, 0.75f, 0.75f};
inline constexpr std::array<float, 3> kMedianColor{1.0f, 0.55f, 0.1f};
inline constexpr std::array<float, 3> kUnusedSampleColor{0.45f, 0.45f, 0.45f};
// The SP that moved (larger, with an arrow from where it was, a ring there).
inline constexpr std::array<float, 3> kMovingSpColor{1.0f, 0.3f, 0.75f};
// FP-net's detections by their visibility decision: right or wrong against the truth, or
// unknown (no truth).
inline constexpr std::array<float, 3> kDecisionRightColor{0.3f, 0.95f, 0.4f};
inline constexpr std::array<float, 3> kDecisionWrongColor{1.0f, 0.15f, 0.15f};
inline constexpr std::array<float, 3> kDetectionColor{0.75f, 0.55f, 1.0f};

// Marker shapes, as markers.vert reads them: a detection is a plus where judged visible, a
// diagonal cross where judged occluded.
enum class MarkerShape { Disc = 0, Ring = 1, Square = 2, Plus = 3, Cross = 4 };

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
  // Uploads the map layer (empty values: none); the range is the map's own.
  void upload_map(const MapView& map);
  // Uploads a hypothesis: its mesh (the registered shape at its pose), its FPs, SPs and the
  // SP's path, drawn over the ground truth. nullptr: none.
  void upload_hypothesis(const HypothesisOverlay* hypothesis);
  // Uploads the hypothesis the shown one is compared with (compare.h): its mesh and FPs in
  // their own colour, over the shown one's. nullptr: none.
  void upload_compared(const HypothesisOverlay* compared);

  // Draws the uploaded scene into the current framebuffer (already cleared). The mesh layers
  // (the wireframes, by far the costliest layers on a software renderer: 33k lines for the ICT
  // model, ~12 ms of llvmpipe a frame, measured; and the shaded surface under them) are drawn
  // into a texture of the framebuffer's size only when a mesh, its look, the camera or the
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
  // The moved SP's arrow (a few image pixels long: drawn at least 3 markers long, in
  // framebuffer pixels, ending at the SP's edge; the ring marks where the SP truly was).
  void draw_move_arrow(const Layers& layers, const Eigen::Matrix3f& to_framebuffer,
                       const Eigen::Matrix3f& to_ndc);
  void draw_mesh(const Layers& layers, int w, int h, const Eigen::Matrix3f& to_ndc);
  // The arrows from `h`'s FPs to the truth's, as the shown (or the compared) hypothesis's.
  void set_residuals(const HypothesisOverlay* h, bool compared);

  GLuint quad_program_ = 0, line_program_ = 0, marker_program_ = 0, shaded_program_ = 0;
  GLuint empty_vao_ = 0, image_texture_ = 0, map_texture_ = 0;
  MeshLayer hypothesis_mesh_, true_mesh_, compared_mesh_;
  Eigen::Matrix2Xf true_fps_;  // where the residuals point (empty: no truth)
  GLuint compared_vao_ = 0, compared_vbo_ = 0, residual_vao_ = 0, residual_vbo_ = 0;
  Range compared_markers_, residuals_, compared_residuals_;  // residuals: shown, then compared
  // The shown hypothesis's arrows and the compared one's, kept apart so that either is
  // replaced alone; the buffer holds the first, then the second.
  std::array<std::vector<float>, 2> residual_lines_;
  GLuint occluder_vao_ = 0, occluder_vbo_ = 0;
  GLuint marker_vao_ = 0, marker_vbo_ = 0;
  GLuint hypothesis_vao_ = 0, hypothesis_vbo_ = 0, path_vao_ = 0, path_vbo_ = 0;
  GLuint sample_vao_ = 0, sample_vbo_ = 0, sample_line_vao_ = 0, sample_line_vbo_ = 0;
  GLuint retrieval_vao_ = 0, retrieval_vbo_ = 0;
  GLuint detection_vao_ = 0, detection_vbo_ = 0, arrow_vao_ = 0, arrow_vbo_ = 0;
  Range detections_;
  std::optional<std::pair<Eigen::Vector2f, Eigen::Vector2f>> move_;  // the moved SP: from, to
  Range hypothesis_markers_, path_;
  Range descriptor_samples_, line_samples_;  // in the sample markers
  Range patterns_, sampling_lines_;          // in the sample lines
  Range retrieval_;
  Range occluder_lines_, face_box_, landmarks_;  // the face box in the occluders' buffer
  // The mesh layers' cache: valid for what `cached_` says until a mesh moves.
  struct MeshCacheKey {
    cv::Size size;
    Eigen::Matrix3f to_ndc = Eigen::Matrix3f::Zero();
    bool wireframe = false, shaded = false, true_mesh = false, compared = false;
    float shaded_opacity = 0, mesh_opacity = 0;
    bool operator==(const MeshCacheKey& o) const {
      return size == o.size && to_ndc == o.to_ndc && wireframe == o.wireframe &&
             shaded == o.shaded && true_mesh == o.true_mesh && compared == o.compared &&
             shaded_opacity == o.shaded_opacity && mesh_opacity == o.mesh_opacity;
    }
  };
  GLuint mesh_cache_fbo_ = 0, mesh_cache_texture_ = 0, mesh_cache_depth_ = 0;
  MeshCacheKey cached_;
  bool mesh_cache_valid_ = false;
  cv::Size image_size_;
  bool has_map_ = false;
  Eigen::Matrix3f map_quad_ = Eigen::Matrix3f::Identity();
};

}  // namespace shr::ui
