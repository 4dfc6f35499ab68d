#include "shr/ui/overlay_renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "shader_sources.h"
#include "shr/ui/colormap.h"
#include "shr/ui/gl_helpers.h"

namespace shr::ui {

using gl::make_2d_vao;
using gl::new_vao;
using gl::set_matrix;
using gl::unit_to_pixels;
using gl::upload_buffer;
using gl::upload_texture;

namespace {

// Image pixels -> normalised device coordinates for the current framebuffer.
Eigen::Matrix3f image_to_ndc(const cv::Size& image, const ViewState& view, int w, int h) {
  Eigen::Matrix3f to_ndc;
  to_ndc << 2.0f / w, 0, -1, 0, -2.0f / h, 1, 0, 0, 1;
  return to_ndc * image_to_framebuffer(image, view, w, h);
}

struct Marker {
  float x, y, r, g, b, a, size, shape;
};

template <int N>
MarkerShape shape_of(const std::optional<Visibility<N>>& v, int i) {
  if (!v) return MarkerShape::Disc;
  if (v->externally_occluded[i]) return MarkerShape::Square;
  return v->self_occluded[i] ? MarkerShape::Ring : MarkerShape::Disc;
}

template <int N>
void add_markers(std::vector<Marker>& out, const Eigen::Matrix2Xf& points,
                 const std::optional<Visibility<N>>& visibility, const std::array<float, 3>& rgb,
                 float size) {
  for (int i = 0; i < points.cols(); ++i) {
    out.push_back({points(0, i), points(1, i), rgb[0], rgb[1], rgb[2], 1.0f, size,
                   static_cast<float>(shape_of(visibility, i))});
  }
}

// The segments of a polyline (closed: back to its first point) as GL_LINES vertices.
void add_segments(std::vector<float>& out, const Eigen::Matrix2Xf& p, bool closed) {
  const Eigen::Index n = p.cols(), segments = closed ? n : n - 1;
  for (Eigen::Index i = 0; i < segments; ++i) {
    const Eigen::Index next = (i + 1) % n;
    out.insert(out.end(), {p(0, i), p(1, i), p(0, next), p(1, next)});
  }
}

// An arrow from `from` to `to` as GL_LINES vertices: the shaft and a head of two strokes a
// quarter of its length (at most 6 image pixels) long.
void add_arrow(std::vector<float>& out, const Eigen::Vector2f& from, const Eigen::Vector2f& to) {
  const Eigen::Vector2f d = to - from;
  const float length = d.norm();
  if (!(length > 1e-3f)) return;
  out.insert(out.end(), {from.x(), from.y(), to.x(), to.y()});
  const Eigen::Vector2f back = -d / length * std::min(6.0f, 0.25f * length);
  const Eigen::Vector2f side(-back.y() * 0.5f, back.x() * 0.5f);
  for (const Eigen::Vector2f& stroke : {Eigen::Vector2f(back + side), Eigen::Vector2f(back - side)})
    out.insert(out.end(), {to.x(), to.y(), to.x() + stroke.x(), to.y() + stroke.y()});
}

// One of τ's or s3's samples: coloured by value on the maps' scale; a disc where its bit is
// 1 (the map rises that way), a ring where it is 0; grey for an occluded FP's unused samples.
Marker sample_marker(const Eigen::Vector2f& p, float value, float max, bool bit, bool used,
                     float size) {
  if (!used) {
    const auto& g = kUnusedSampleColor;
    return {p.x(), p.y(), g[0], g[1], g[2], 0.8f, size, static_cast<float>(MarkerShape::Ring)};
  }
  const auto c = colormap(value / max);
  return {p.x(), p.y(), c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f, size,
          static_cast<float>(bit ? MarkerShape::Disc : MarkerShape::Ring)};
}

void add_descriptor_samples(std::vector<Marker>& out, const DescriptorSamples& d, float max) {
  for (Eigen::Index i = 0; i < d.points.cols(); ++i)
    out.push_back(sample_marker(d.points.col(i), d.values[i], max, d.bits[i] > 0.5f, d.used, 0.7f));
}

// FP-net's detections x_a with the visibility decisions: a plus where judged visible, a cross
// where judged occluded; coloured by whether the truth agrees (evaluation.h), where known.
std::vector<Marker> detection_markers(const Registration& r) {
  const Trace& t = r.trace;
  const bool known = r.figures.visibility_decisions.has_value();
  std::vector<Marker> out;
  for (int k = 0; k < t.detected_fps.cols(); ++k) {
    const bool occluded = !t.visible[k];
    const auto& rgb = !known ? kDetectionColor
                      : occluded == r.figures.occluded[k] ? kDecisionRightColor
                                                           : kDecisionWrongColor;
    out.push_back({t.detected_fps(0, k), t.detected_fps(1, k), rgb[0], rgb[1], rgb[2], 1.0f, 1.5f,
                   static_cast<float>(occluded ? MarkerShape::Cross : MarkerShape::Plus)});
  }
  return out;
}

// An arrow from `tail` to `tip` (framebuffer pixels) as GL_TRIANGLES: a shaft `width` wide
// and a head `head` long and wide.
std::vector<Eigen::Vector2f> arrow_triangles(const Eigen::Vector2f& tail, const Eigen::Vector2f& tip,
                                             float width, float head) {
  const Eigen::Vector2f d = (tip - tail).normalized(), n(-d.y(), d.x());
  const Eigen::Vector2f neck = tip - head * d, w = 0.5f * width * n, h = 0.5f * head * n;
  return {tail - w, tail + w, neck + w, tail - w, neck + w, neck - w, neck - h, neck + h, tip};
}

// A rectangle's four edges as GL_LINES vertices.
std::vector<float> rectangle_lines(const cv::Rect2f& r) {
  std::vector<float> v;
  if (r.area() <= 0) return v;
  Eigen::Matrix2Xf corners(2, 4);
  corners << r.x, r.br().x, r.br().x, r.x, r.y, r.y, r.br().y, r.br().y;
  add_segments(v, corners, true);
  return v;
}

std::vector<float> occluder_lines(const std::vector<Occluder>& occluders) {
  std::vector<float> v;
  for (const Occluder& o : occluders) {
    const std::vector<float> edges = rectangle_lines(o.rect);
    v.insert(v.end(), edges.begin(), edges.end());
  }
  return v;
}

// The framebuffer rectangle (GL's window coordinates: x, y from the bottom left, width,
// height) that covers `image_box` through `to_ndc`, a pixel wider all round for the lines.
std::array<GLint, 4> framebuffer_rect(const Eigen::AlignedBox2f& image_box,
                                      const Eigen::Matrix3f& to_ndc, int w, int h) {
  if (image_box.isEmpty()) return {0, 0, 0, 0};
  Eigen::AlignedBox2f window;
  for (const auto corner : {Eigen::AlignedBox2f::BottomLeft, Eigen::AlignedBox2f::BottomRight,
                            Eigen::AlignedBox2f::TopLeft, Eigen::AlignedBox2f::TopRight}) {
    const Eigen::Vector2f ndc = (to_ndc * image_box.corner(corner).homogeneous()).hnormalized();
    window.extend(((ndc.array() + 1.0f) * 0.5f * Eigen::Array2f(w, h)).matrix());
  }
  const auto x0 = std::clamp(static_cast<int>(std::floor(window.min().x())) - 1, 0, w);
  const auto y0 = std::clamp(static_cast<int>(std::floor(window.min().y())) - 1, 0, h);
  const auto x1 = std::clamp(static_cast<int>(std::ceil(window.max().x())) + 1, 0, w);
  const auto y1 = std::clamp(static_cast<int>(std::ceil(window.max().y())) + 1, 0, h);
  return {x0, y0, x1 - x0, y1 - y0};
}

GLuint make_marker_vao(GLuint vbo) {
  const GLuint vao = new_vao(vbo);
  const auto attribute = [](GLuint index, GLint size, size_t offset) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, sizeof(Marker),
                          reinterpret_cast<const void*>(offset));
  };
  attribute(0, 2, offsetof(Marker, x));
  attribute(1, 4, offsetof(Marker, r));
  attribute(2, 2, offsetof(Marker, size));
  return vao;
}

}  // namespace

OverlayRenderer::OverlayRenderer() {
  quad_program_ = gl::link_program(shaders::image_vert, shaders::image_frag, "image");
  line_program_ = gl::link_program(shaders::lines_vert, shaders::lines_frag, "lines");
  marker_program_ = gl::link_program(shaders::markers_vert, shaders::markers_frag, "markers");
  shaded_program_ = gl::link_program(shaders::shaded_vert, shaders::shaded_frag, "shaded");
  glGenVertexArrays(1, &empty_vao_);
  glGenTextures(1, &image_texture_);
  glGenTextures(1, &map_texture_);
  glGenTextures(1, &mesh_cache_texture_);
  glGenFramebuffers(1, &mesh_cache_fbo_);
  glGenRenderbuffers(1, &mesh_cache_depth_);
  glGenBuffers(1, &occluder_vbo_);
  glGenBuffers(1, &marker_vbo_);
  occluder_vao_ = make_2d_vao(occluder_vbo_);

  glGenBuffers(1, &hypothesis_vbo_);
  glGenBuffers(1, &path_vbo_);
  glGenBuffers(1, &sample_vbo_);
  glGenBuffers(1, &sample_line_vbo_);
  glGenBuffers(1, &retrieval_vbo_);
  glGenBuffers(1, &detection_vbo_);
  glGenBuffers(1, &arrow_vbo_);
  glGenBuffers(1, &compared_vbo_);
  glGenBuffers(1, &residual_vbo_);
  marker_vao_ = make_marker_vao(marker_vbo_);
  hypothesis_vao_ = make_marker_vao(hypothesis_vbo_);
  path_vao_ = make_2d_vao(path_vbo_);
  sample_vao_ = make_marker_vao(sample_vbo_);
  sample_line_vao_ = make_2d_vao(sample_line_vbo_);
  retrieval_vao_ = make_marker_vao(retrieval_vbo_);
  compared_vao_ = make_marker_vao(compared_vbo_);
  residual_vao_ = make_2d_vao(residual_vbo_);
  detection_vao_ = make_marker_vao(detection_vbo_);
  arrow_vao_ = make_2d_vao(arrow_vbo_);
  glBindVertexArray(0);
}

OverlayRenderer::~OverlayRenderer() {
  glDeleteProgram(quad_program_);
  glDeleteProgram(line_program_);
  glDeleteProgram(marker_program_);
  glDeleteProgram(shaded_program_);
  const GLuint buffers[] = {occluder_vbo_,    marker_vbo_,      hypothesis_vbo_, path_vbo_,
                            sample_vbo_,      sample_line_vbo_, retrieval_vbo_,  compared_vbo_,
                            residual_vbo_,    detection_vbo_,   arrow_vbo_};
  glDeleteBuffers(static_cast<GLsizei>(std::size(buffers)), buffers);
  const GLuint arrays[] = {empty_vao_,    occluder_vao_, marker_vao_,      hypothesis_vao_,
                           path_vao_,     sample_vao_,   sample_line_vao_, retrieval_vao_,
                           compared_vao_, residual_vao_, detection_vao_,   arrow_vao_};
  glDeleteVertexArrays(static_cast<GLsizei>(std::size(arrays)), arrays);
  const GLuint textures[] = {image_texture_, map_texture_, mesh_cache_texture_};
  glDeleteTextures(3, textures);
  glDeleteFramebuffers(1, &mesh_cache_fbo_);
  glDeleteRenderbuffers(1, &mesh_cache_depth_);
}

void OverlayRenderer::upload(const Scene& scene) {
  const Sample& s = scene.sample;
  image_size_ = s.image.size();
  upload_texture(image_texture_, s.image, GL_RGB, GL_LINEAR);

  mesh_cache_valid_ = false;
  true_mesh_.clear();
  if (scene.mesh) {
    true_mesh_.set_shape(scene.mesh->shape, scene.mesh->triangles);
    true_mesh_.set_pose(&scene.mesh->pose);
  }
  hypothesis_mesh_.clear();
  compared_mesh_.clear();
  if (scene.registration) {
    const RegistrationModel& m = *scene.registration->registered;
    hypothesis_mesh_.set_shape(m.vertices, m.model->triangles);
    compared_mesh_.set_shape(m.vertices, m.model->triangles);  // another policy: the same shape
  }
  for (std::vector<float>& lines : residual_lines_) lines.clear();
  upload_truth(s);
  upload_hypothesis(nullptr);
  upload_compared(nullptr);

  // The SP initialisation's retrieved shapes and their median, when it retrieved.
  std::vector<Marker> markers;
  if (scene.registration && !scene.registration->trace.init.retrieved.empty()) {
    const SpInitialisation& init = scene.registration->trace.init;
    for (const Eigen::Matrix2Xf& shape : init.retrieved)
      add_markers<kNumFPs>(markers, shape, std::nullopt, kRetrievedColor, 0.5f);
    for (Marker& m : markers) m.shape = static_cast<float>(MarkerShape::Square);
    add_markers<kNumFPs>(markers, init.median, std::nullopt, kMedianColor, 0.75f);
  }
  retrieval_ = {0, static_cast<GLsizei>(markers.size())};
  upload_buffer(retrieval_vbo_, markers.data(), markers.size() * sizeof(Marker));
  markers = scene.registration ? detection_markers(*scene.registration) : std::vector<Marker>{};
  detections_ = {0, static_cast<GLsizei>(markers.size())};
  upload_buffer(detection_vbo_, markers.data(), markers.size() * sizeof(Marker));
  glBindVertexArray(0);
}

void OverlayRenderer::upload_truth(const Sample& s) {
  std::vector<Marker> markers;
  std::vector<float> lines;
  if (s.truth) {
    add_markers(markers, s.truth->nfps, s.truth->nfp_visibility, kNfpColor, 0.85f);
    add_markers(markers, s.truth->fps, s.truth->fp_visibility, kFpColor, 1.0f);
    lines = occluder_lines(s.truth->occluders);
  }
  true_fps_ = s.truth ? s.truth->fps : Eigen::Matrix2Xf(2, 0);  // where the residuals point
  occluder_lines_ = {0, static_cast<GLsizei>(lines.size() / 2)};
  // The face's box, and every other face the detector found (a click on one registers it).
  std::vector<float> box = rectangle_lines(face_box(s));
  for (const cv::Rect2f& other : detected_landmark_boxes(s)) {
    const std::vector<float> more = rectangle_lines(other);
    box.insert(box.end(), more.begin(), more.end());
  }
  lines.insert(lines.end(), box.begin(), box.end());
  face_box_ = {occluder_lines_.count, static_cast<GLsizei>(box.size() / 2)};
  landmarks_ = {0, static_cast<GLsizei>(markers.size())};
  upload_buffer(marker_vbo_, markers.data(), markers.size() * sizeof(Marker));
  upload_buffer(occluder_vbo_, lines.data(), lines.size() * sizeof(float));
}

void OverlayRenderer::upload_hypothesis(const HypothesisOverlay* h) {
  hypothesis_markers_ = path_ = descriptor_samples_ = line_samples_ = patterns_ =
      sampling_lines_ = {};
  mesh_cache_valid_ = false;
  hypothesis_mesh_.set_pose(h && h->valid ? &h->pose : nullptr);
  set_residuals(h, false);
  move_.reset();
  if (!h) return;
  std::vector<Marker> markers;
  add_markers<kNumFPs>(markers, h->initial_sps, std::nullopt, kSpColor, 1.1f);
  for (Marker& m : markers) m.shape = static_cast<float>(MarkerShape::Ring);
  add_markers<kNumNFPs>(markers, h->projected.nfps, std::nullopt, kHypothesisNfpColor, 0.7f);
  add_markers<kNumFPs>(markers, h->projected.fps, std::nullopt, kHypothesisFpColor, 0.9f);
  if (h->move) {  // where the moved SP was, under the SPs
    const Eigen::Vector2f& from = h->move->from;
    const auto& c = kMovingSpColor;
    markers.push_back({from.x(), from.y(), c[0], c[1], c[2], 0.9f, 1.0f,
                       static_cast<float>(MarkerShape::Ring)});
  }
  const size_t first_sp = markers.size();
  add_markers<kNumFPs>(markers, h->sps, std::nullopt, kSpColor, 1.4f);
  if (h->move && h->move->sp < h->sps.cols()) {
    Marker& moved = markers[first_sp + static_cast<size_t>(h->move->sp)];
    moved.r = kMovingSpColor[0], moved.g = kMovingSpColor[1], moved.b = kMovingSpColor[2];
    moved.size = 1.8f;
    move_.emplace(h->move->from, h->sps.col(h->move->sp));
  }
  hypothesis_markers_ = {0, static_cast<GLsizei>(markers.size())};
  upload_buffer(hypothesis_vbo_, markers.data(), markers.size() * sizeof(Marker));
  // The SP's path as GL_LINES segments.
  std::vector<float> path;
  add_segments(path, h->sp_path, false);
  path_ = {0, static_cast<GLsizei>(path.size() / 2)};
  upload_buffer(path_vbo_, path.data(), path.size() * sizeof(float));

  // τ's samples, then s3's; the patterns' squares, then the sampling lines.
  markers.clear();
  for (const DescriptorSamples& d : h->state.fps) add_descriptor_samples(markers, d, h->fp_max);
  for (const DescriptorSamples& d : h->state.nfps) add_descriptor_samples(markers, d, h->nfp_max);
  descriptor_samples_ = {0, static_cast<GLsizei>(markers.size())};
  for (const LineSamples& line : h->lines) {
    for (Eigen::Index i = 0; i < line.points.cols(); ++i)
      markers.push_back(sample_marker(line.points.col(i), line.values[i], h->nfp_max, true, true, 0.4f));
  }
  line_samples_ = {descriptor_samples_.count,
                   static_cast<GLsizei>(markers.size()) - descriptor_samples_.count};
  upload_buffer(sample_vbo_, markers.data(), markers.size() * sizeof(Marker));
  std::vector<float> lines;
  for (Eigen::Index k = 0; k + 3 < h->patterns.cols(); k += 4)
    add_segments(lines, h->patterns.middleCols(k, 4), true);
  patterns_ = {0, static_cast<GLsizei>(lines.size() / 2)};
  for (const LineSamples& line : h->lines) add_segments(lines, line.points, false);
  sampling_lines_ = {patterns_.count, static_cast<GLsizei>(lines.size() / 2) - patterns_.count};
  upload_buffer(sample_line_vbo_, lines.data(), lines.size() * sizeof(float));
}

void OverlayRenderer::upload_compared(const HypothesisOverlay* c) {
  mesh_cache_valid_ = false;
  compared_mesh_.set_pose(c && c->valid ? &c->pose : nullptr);
  std::vector<Marker> markers;
  if (c && c->valid) add_markers<kNumFPs>(markers, c->projected.fps, std::nullopt, kCompareColor, 0.6f);
  compared_markers_ = {0, static_cast<GLsizei>(markers.size())};
  upload_buffer(compared_vbo_, markers.data(), markers.size() * sizeof(Marker));
  set_residuals(c, true);
}

void OverlayRenderer::set_residuals(const HypothesisOverlay* h, bool compared) {
  std::vector<float>& mine = residual_lines_[compared ? 1 : 0];
  mine.clear();
  if (h && h->valid && true_fps_.cols() == h->projected.fps.cols()) {
    for (Eigen::Index k = 0; k < true_fps_.cols(); ++k) add_arrow(mine, h->projected.fps.col(k), true_fps_.col(k));
  }
  const std::vector<float>& shown = residual_lines_[0];
  const std::vector<float>& other = residual_lines_[1];
  residuals_ = {0, static_cast<GLsizei>(shown.size() / 2)};
  compared_residuals_ = {residuals_.count, static_cast<GLsizei>(other.size() / 2)};
  std::vector<float> both = shown;
  both.insert(both.end(), other.begin(), other.end());
  upload_buffer(residual_vbo_, both.data(), both.size() * sizeof(float));
}

void OverlayRenderer::upload_map(const MapView& map) {
  has_map_ = !map.values.empty();
  if (!has_map_) return;
  double lo = 0, hi = 0;
  cv::minMaxLoc(map.values, &lo, &hi);
  upload_texture(map_texture_, colorize(map.values, static_cast<float>(lo), static_cast<float>(hi)),
                 GL_RGBA, GL_LINEAR);
  Eigen::Matrix3f to_image = Eigen::Matrix3f::Identity();
  to_image.topRows<2>() = map.map_to_image;
  map_quad_ = to_image * unit_to_pixels(map.values.size());
}

void OverlayRenderer::draw_quad(GLuint texture, const Eigen::Matrix3f& quad_to_image, float opacity,
                                const Eigen::Matrix3f& to_ndc) const {
  glUseProgram(quad_program_);
  set_matrix(quad_program_, "u_image_to_ndc", to_ndc);
  set_matrix(quad_program_, "u_quad_to_image", quad_to_image);
  glUniform1f(glGetUniformLocation(quad_program_, "u_opacity"), opacity);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glUniform1i(glGetUniformLocation(quad_program_, "u_texture"), 0);
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void OverlayRenderer::draw_lines(GLuint vao, Range range, bool indexed,
                                 const std::array<float, 3>& rgb, float opacity,
                                 const Eigen::Matrix3f& to_ndc) const {
  if (range.count <= 0) return;
  glUseProgram(line_program_);
  set_matrix(line_program_, "u_image_to_ndc", to_ndc);
  glUniform4f(glGetUniformLocation(line_program_, "u_color"), rgb[0], rgb[1], rgb[2], opacity);
  glBindVertexArray(vao);
  if (indexed) {
    glDrawElements(GL_LINES, range.count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(range.first * sizeof(GLuint)));
  } else {
    glDrawArrays(GL_LINES, range.first, range.count);
  }
}

void OverlayRenderer::draw_markers(GLuint vao, Range range, const Layers& layers,
                                   const Eigen::Matrix3f& to_ndc) const {
  if (range.count <= 0) return;
  glEnable(GL_PROGRAM_POINT_SIZE);
  glUseProgram(marker_program_);
  set_matrix(marker_program_, "u_image_to_ndc", to_ndc);
  glUniform1f(glGetUniformLocation(marker_program_, "u_point_size"), layers.marker_size);
  glBindVertexArray(vao);
  glDrawArrays(GL_POINTS, range.first, range.count);
}

void OverlayRenderer::draw_move_arrow(const Layers& layers, const Eigen::Matrix3f& to_fb,
                                      const Eigen::Matrix3f& to_ndc) {
  if (!move_) return;
  const Eigen::Vector2f from = (to_fb * move_->first.homogeneous()).hnormalized();
  const Eigen::Vector2f to = (to_fb * move_->second.homogeneous()).hnormalized();
  if ((to - from).norm() < 1e-3f) return;
  const float size = layers.marker_size;
  const Eigen::Vector2f d = (to - from).normalized();
  const Eigen::Vector2f tip = to - 0.5f * 1.8f * size * d;  // at the moved SP's edge
  const Eigen::Vector2f tail = tip - std::max((to - from).norm(), 3.0f * size) * d;
  const Eigen::Matrix3f to_image = to_fb.inverse();
  // A dark arrow under a lighter one: its outline.
  std::vector<float> v;
  for (const auto& [extra, push] : {std::pair{3.0f, 1.5f}, std::pair{0.0f, 0.0f}}) {
    for (const Eigen::Vector2f& p : arrow_triangles(tail - push * d, tip + push * d,
                                                    0.25f * size + extra, size + extra)) {
      const Eigen::Vector2f q = (to_image * p.homogeneous()).hnormalized();
      v.insert(v.end(), {q.x(), q.y()});
    }
  }
  upload_buffer(arrow_vbo_, v.data(), v.size() * sizeof(float));
  glUseProgram(line_program_);
  set_matrix(line_program_, "u_image_to_ndc", to_ndc);
  glBindVertexArray(arrow_vao_);
  const GLsizei half = static_cast<GLsizei>(v.size() / 4);
  const auto& c = kMovingSpColor;
  glUniform4f(glGetUniformLocation(line_program_, "u_color"), 0.12f * c[0], 0.12f * c[1],
              0.12f * c[2], 1.0f);
  glDrawArrays(GL_TRIANGLES, 0, half);
  glUniform4f(glGetUniformLocation(line_program_, "u_color"), c[0], c[1], c[2], 1.0f);
  glDrawArrays(GL_TRIANGLES, half, half);
}

void OverlayRenderer::draw_mesh(const Layers& layers, int w, int h, const Eigen::Matrix3f& m) {
  MeshLook hypothesis, truth;
  hypothesis.wireframe = layers.mesh, hypothesis.shaded = layers.shaded;
  hypothesis.wire_color = kMeshColor, hypothesis.wire_opacity = layers.mesh_opacity;
  hypothesis.shaded_opacity = layers.shaded_opacity;
  truth.wireframe = layers.true_mesh, truth.shaded = false;
  truth.wire_color = kTrueMeshColor, truth.wire_opacity = layers.mesh_opacity;
  MeshLook compared = truth;
  compared.wireframe = true;  // whenever there is one: it was asked for, so it stands out
  compared.wire_color = kCompareColor, compared.wire_opacity = std::max(0.7f, layers.mesh_opacity);
  const bool any = (hypothesis_mesh_.shown() && (hypothesis.wireframe || hypothesis.shaded)) ||
                   (true_mesh_.shown() && truth.wireframe) || compared_mesh_.shown();
  if (!any) return;
  const MeshCacheKey key{{w, h}, m, layers.mesh, layers.shaded, layers.true_mesh,
                         compared_mesh_.shown(), layers.shaded_opacity, layers.mesh_opacity};
  // The cache is cleared, drawn and composited only where the meshes lie: full-frame passes
  // are what a software rasteriser pays for most (a 1280x800 composite cost ~5 ms).
  Eigen::AlignedBox2f meshes;
  for (const MeshLayer* mesh : {&hypothesis_mesh_, &true_mesh_, &compared_mesh_}) {
    if (mesh->shown()) meshes.extend(mesh->image_bounds());
  }
  const std::array<GLint, 4> rect = framebuffer_rect(meshes, m, w, h);
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect[0], rect[1], rect[2], rect[3]);
  if (!mesh_cache_valid_ || !(key == cached_)) {
    GLint target = 0;  // the framebuffer being drawn, bound again after the cache
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &target);
    if (cached_.size != key.size) {
      glBindTexture(GL_TEXTURE_2D, mesh_cache_texture_);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glBindRenderbuffer(GL_RENDERBUFFER, mesh_cache_depth_);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
      glBindFramebuffer(GL_FRAMEBUFFER, mesh_cache_fbo_);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                             mesh_cache_texture_, 0);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                mesh_cache_depth_);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, mesh_cache_fbo_);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    // Premultiplied colour and accumulated coverage, composited below with (1, 1 - alpha).
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    const MeshPrograms programs{line_program_, shaded_program_};
    // The surface under both wireframes: the truth's shows through where they differ.
    hypothesis_mesh_.draw_surface(programs, hypothesis, m);
    true_mesh_.draw_wireframe(programs, truth, m);
    compared_mesh_.draw_wireframe(programs, compared, m);
    hypothesis_mesh_.draw_wireframe(programs, hypothesis, m);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
    cached_ = key;
    mesh_cache_valid_ = true;
  }
  // The texture covers normalised device coordinates edge to edge.
  Eigen::Matrix3f unit_to_ndc;
  unit_to_ndc << 2, 0, -1, 0, 2, -1, 0, 0, 1;
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  draw_quad(mesh_cache_texture_, unit_to_ndc, 1.0f, Eigen::Matrix3f::Identity());
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_SCISSOR_TEST);
}

void OverlayRenderer::draw(const ViewState& view, int w, int h) {
  if (image_size_.empty()) return;
  const Eigen::Matrix3f m = image_to_ndc(image_size_, view, w, h);
  glViewport(0, 0, w, h);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_DEPTH_TEST);
  const Layers& layers = view.layers;

  if (layers.image)
    draw_quad(image_texture_, unit_to_pixels(image_size_), layers.image_opacity, m);
  if (has_map_ && layers.map != MapLayer::None)
    draw_quad(map_texture_, map_quad_, layers.map_opacity, m);
  draw_mesh(layers, w, h, m);
  if (layers.occluders) draw_lines(occluder_vao_, occluder_lines_, false, kOccluderColor, 1.0f, m);
  if (layers.face_box) draw_lines(occluder_vao_, face_box_, false, kFaceBoxColor, 1.0f, m);
  if (layers.landmarks) draw_markers(marker_vao_, landmarks_, layers, m);
  if (layers.retrieval) draw_markers(retrieval_vao_, retrieval_, layers, m);
  if (layers.detections) draw_markers(detection_vao_, detections_, layers, m);
  if (layers.sampling_lines) {
    draw_lines(sample_line_vao_, sampling_lines_, false, kSamplingLineColor, 0.8f, m);
    draw_markers(sample_vao_, line_samples_, layers, m);
  }
  if (layers.descriptors) {
    draw_lines(sample_line_vao_, patterns_, false, kPatternColor, 0.45f, m);
    draw_markers(sample_vao_, descriptor_samples_, layers, m);
  }
  if (layers.residuals) {
    draw_lines(residual_vao_, residuals_, false, kHypothesisFpColor, 1.0f, m);
    draw_lines(residual_vao_, compared_residuals_, false, kCompareColor, 1.0f, m);
  }
  draw_markers(compared_vao_, compared_markers_, layers, m);
  if (layers.sps) {
    draw_lines(path_vao_, path_, false, kSpColor, 1.0f, m);
    draw_move_arrow(layers, image_to_framebuffer(image_size_, view, w, h), m);
    draw_markers(hypothesis_vao_, hypothesis_markers_, layers, m);
  }
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace shr::ui
