#include "shr/ui/overlay_renderer.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "shader_sources.h"
#include "shr/ui/colormap.h"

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

void set_matrix(GLuint program, const char* name, const Eigen::Matrix3f& m) {
  glUniformMatrix3fv(glGetUniformLocation(program, name), 1, GL_FALSE, m.data());
}

// Image pixels -> normalised device coordinates for the current framebuffer.
Eigen::Matrix3f image_to_ndc(const cv::Size& image, const ViewState& view, int w, int h) {
  Eigen::Matrix3f to_ndc;
  to_ndc << 2.0f / w, 0, -1, 0, -2.0f / h, 1, 0, 0, 1;
  return to_ndc * image_to_framebuffer(image, view, w, h);
}

// The unit square onto a grid of `size` pixels whose centres sit at integer coordinates.
Eigen::Matrix3f unit_to_pixels(const cv::Size& size) {
  Eigen::Matrix3f m;
  m << static_cast<float>(size.width), 0, -0.5f, 0, static_cast<float>(size.height), -0.5f, 0, 0, 1;
  return m;
}

void upload_texture(GLuint texture, const cv::Mat& pixels, GLenum format, GLenum min_filter) {
  const cv::Mat p = pixels.isContinuous() ? pixels : pixels.clone();
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, format == GL_RGB ? GL_RGB8 : GL_RGBA8, p.cols, p.rows, 0, format,
               GL_UNSIGNED_BYTE, p.data);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(min_filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);  // zoomed pixels stay sharp
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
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

// The four edges of each occluder as GL_LINES vertices.
std::vector<float> occluder_lines(const std::vector<Occluder>& occluders) {
  std::vector<float> v;
  for (const Occluder& o : occluders) {
    Eigen::Matrix2Xf corners(2, 4);
    corners << o.rect.x, o.rect.br().x, o.rect.br().x, o.rect.x, o.rect.y, o.rect.y, o.rect.br().y,
        o.rect.br().y;
    add_segments(v, corners, true);
  }
  return v;
}

// A new vertex array reading `vbo`, left bound.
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

void upload_buffer(GLuint vbo, const void* data, size_t bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_DYNAMIC_DRAW);
}

}  // namespace

OverlayRenderer::OverlayRenderer() {
  quad_program_ = link(shaders::image_vert, shaders::image_frag, "image");
  line_program_ = link(shaders::lines_vert, shaders::lines_frag, "lines");
  marker_program_ = link(shaders::markers_vert, shaders::markers_frag, "markers");
  glGenVertexArrays(1, &empty_vao_);
  glGenTextures(1, &image_texture_);
  glGenTextures(1, &map_texture_);
  glGenTextures(1, &mesh_cache_texture_);
  glGenTextures(1, &shaded_texture_);
  glGenFramebuffers(1, &mesh_cache_fbo_);
  glGenBuffers(1, &mesh_vbo_);
  glGenBuffers(1, &mesh_ibo_);
  glGenBuffers(1, &occluder_vbo_);
  glGenBuffers(1, &marker_vbo_);
  mesh_vao_ = make_2d_vao(mesh_vbo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_ibo_);
  occluder_vao_ = make_2d_vao(occluder_vbo_);

  glGenBuffers(1, &hypothesis_vbo_);
  glGenBuffers(1, &path_vbo_);
  glGenBuffers(1, &sample_vbo_);
  glGenBuffers(1, &sample_line_vbo_);
  glGenBuffers(1, &retrieval_vbo_);
  marker_vao_ = make_marker_vao(marker_vbo_);
  hypothesis_vao_ = make_marker_vao(hypothesis_vbo_);
  path_vao_ = make_2d_vao(path_vbo_);
  sample_vao_ = make_marker_vao(sample_vbo_);
  sample_line_vao_ = make_2d_vao(sample_line_vbo_);
  retrieval_vao_ = make_marker_vao(retrieval_vbo_);
  glBindVertexArray(0);
}

OverlayRenderer::~OverlayRenderer() {
  glDeleteProgram(quad_program_);
  glDeleteProgram(line_program_);
  glDeleteProgram(marker_program_);
  const GLuint buffers[] = {mesh_vbo_,       mesh_ibo_,   occluder_vbo_,    marker_vbo_,
                            hypothesis_vbo_, path_vbo_,   sample_vbo_,      sample_line_vbo_,
                            retrieval_vbo_};
  glDeleteBuffers(static_cast<GLsizei>(std::size(buffers)), buffers);
  const GLuint arrays[] = {empty_vao_,      mesh_vao_,  occluder_vao_, marker_vao_,
                           hypothesis_vao_, path_vao_,  sample_vao_,   sample_line_vao_,
                           retrieval_vao_};
  glDeleteVertexArrays(static_cast<GLsizei>(std::size(arrays)), arrays);
  const GLuint textures[] = {image_texture_, map_texture_, mesh_cache_texture_, shaded_texture_};
  glDeleteTextures(4, textures);
  glDeleteFramebuffers(1, &mesh_cache_fbo_);
}

void OverlayRenderer::upload(const Scene& scene) {
  const Sample& s = scene.sample;
  image_size_ = s.image.size();
  upload_texture(image_texture_, s.image, GL_RGB, GL_LINEAR);

  edges_ = {};
  true_mesh_.resize(2, 0);
  wireframe_ = Wireframe();
  if (scene.mesh) {
    true_mesh_ = scene.mesh->projected.vertices;
    wireframe_ = Wireframe(scene.mesh->triangles, scene.mesh->front_winding);
    set_mesh_positions(true_mesh_);
  }
  upload_hypothesis(nullptr);
  upload_shaded(cv::Mat());

  upload_truth(s);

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
  landmarks_ = {0, static_cast<GLsizei>(markers.size())};
  upload_buffer(marker_vbo_, markers.data(), markers.size() * sizeof(Marker));
  occluder_lines_ = {0, static_cast<GLsizei>(lines.size() / 2)};
  upload_buffer(occluder_vbo_, lines.data(), lines.size() * sizeof(float));
}

void OverlayRenderer::set_mesh_positions(const Eigen::Matrix2Xf& v) {
  mesh_cache_valid_ = false;
  upload_buffer(mesh_vbo_, v.data(), static_cast<size_t>(v.size()) * sizeof(float));
  const std::vector<uint32_t> edges = wireframe_.visible_edges(v);
  edges_ = {0, static_cast<GLsizei>(edges.size())};
  glBindVertexArray(mesh_vao_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(edges.size() * sizeof(uint32_t)),
               edges.data(), GL_DYNAMIC_DRAW);
  glBindVertexArray(0);
}

void OverlayRenderer::upload_hypothesis(const HypothesisOverlay* h) {
  hypothesis_markers_ = path_ = descriptor_samples_ = line_samples_ = patterns_ =
      sampling_lines_ = {};
  if (!h) {
    if (true_mesh_.cols() > 0) set_mesh_positions(true_mesh_);
    return;
  }
  if (h->projected.vertices.cols() == true_mesh_.cols()) set_mesh_positions(h->projected.vertices);
  std::vector<Marker> markers;
  add_markers<kNumFPs>(markers, h->initial_sps, std::nullopt, kSpColor, 1.1f);
  for (Marker& m : markers) m.shape = static_cast<float>(MarkerShape::Ring);
  add_markers<kNumNFPs>(markers, h->projected.nfps, std::nullopt, kHypothesisNfpColor, 0.45f);
  add_markers<kNumFPs>(markers, h->projected.fps, std::nullopt, kHypothesisFpColor, 0.6f);
  add_markers<kNumFPs>(markers, h->sps, std::nullopt, kSpColor, 1.4f);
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

void OverlayRenderer::upload_shaded(const cv::Mat& rgba) {
  has_shaded_ = !rgba.empty();
  mesh_cache_valid_ = false;
  if (has_shaded_) upload_texture(shaded_texture_, rgba, GL_RGBA, GL_LINEAR);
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

void OverlayRenderer::draw_mesh(const Layers& layers, int w, int h, const Eigen::Matrix3f& m) {
  const bool shaded = layers.shaded && has_shaded_, wireframe = layers.mesh && edges_.count > 0;
  if (!shaded && !wireframe) return;
  const MeshCacheKey key{{w, h}, m, shaded, wireframe, layers.shaded_opacity, layers.mesh_opacity};
  if (!mesh_cache_valid_ || !(key == cached_)) {
    GLint target = 0;  // the framebuffer being drawn, bound again after the cache
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &target);
    if (cached_.size != key.size) {
      glBindTexture(GL_TEXTURE_2D, mesh_cache_texture_);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glBindFramebuffer(GL_FRAMEBUFFER, mesh_cache_fbo_);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                             mesh_cache_texture_, 0);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, mesh_cache_fbo_);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    // Premultiplied colour and accumulated coverage, composited below with (1, 1 - alpha).
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    if (shaded) draw_quad(shaded_texture_, unit_to_pixels(image_size_), layers.shaded_opacity, m);
    if (wireframe) draw_lines(mesh_vao_, edges_, true, kMeshColor, layers.mesh_opacity, m);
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
  if (layers.landmarks) draw_markers(marker_vao_, landmarks_, layers, m);
  if (layers.retrieval) draw_markers(retrieval_vao_, retrieval_, layers, m);
  if (layers.sampling_lines) {
    draw_lines(sample_line_vao_, sampling_lines_, false, kSamplingLineColor, 0.8f, m);
    draw_markers(sample_vao_, line_samples_, layers, m);
  }
  if (layers.descriptors) {
    draw_lines(sample_line_vao_, patterns_, false, kPatternColor, 0.45f, m);
    draw_markers(sample_vao_, descriptor_samples_, layers, m);
  }
  if (layers.sps) {
    draw_lines(path_vao_, path_, false, kSpColor, 1.0f, m);
    draw_markers(hypothesis_vao_, hypothesis_markers_, layers, m);
  }
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace shr::ui
