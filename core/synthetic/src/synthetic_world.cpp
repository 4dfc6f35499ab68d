#include "shr/synthetic/synthetic_world.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>

#include "shr/data/occluders.h"
#include "shr/model/contour.h"
#include "shr/model/projected_model.h"
#include "shr/model/software_renderer.h"
#include "shr/model/yaw_limit.h"

namespace shr {

namespace {

using Rng = std::mt19937_64;

// SplitMix64 of (seed, index): independent streams per sample, so samples can be made in any
// order, on any number of threads, and still be the same.
uint64_t sample_seed(uint64_t seed, int index) {
  uint64_t z = seed + 0x9e3779b97f4a7c15ull * (static_cast<uint64_t>(index) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

float uniform(Rng& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

float truncated_normal(Rng& rng, float sigma, float limit) {
  std::normal_distribution<float> n(0.0f, sigma);
  for (;;) {
    const float v = n(rng);
    if (std::abs(v) <= limit) return v;
  }
}

float draw_angle(Rng& rng, PoseDistribution::Kind kind, float max) {
  if (max <= 0) return 0.0f;
  return kind == PoseDistribution::Kind::Uniform ? uniform(rng, -max, max)
                                                 : truncated_normal(rng, 0.5f * max, max);
}

Eigen::VectorXf draw_coefficients(Rng& rng, const std::optional<LinearBasis>& basis, float sigma,
                                  float limit) {
  if (!basis || sigma <= 0 || limit <= 0) return {};
  Eigen::VectorXf c(basis->size());
  for (Eigen::Index i = 0; i < c.size(); ++i) c[i] = truncated_normal(rng, sigma, limit);
  return c;
}

// A backdrop: a vertical gradient between two muted random colours (a grey level with a
// tint) with low-frequency blotches, like an out-of-focus room behind a face.
cv::Mat make_background(const cv::Size& size, Rng& rng) {
  cv::Vec3f top, bottom;
  const float top_grey = uniform(rng, 40, 200), bottom_grey = uniform(rng, 20, 150);
  for (int k = 0; k < 3; ++k) {
    top[k] = top_grey + uniform(rng, -25, 25);
    bottom[k] = bottom_grey + uniform(rng, -25, 25);
  }
  cv::Mat coarse(6, 6, CV_32FC3);
  for (int y = 0; y < coarse.rows; ++y)
    for (int x = 0; x < coarse.cols; ++x) {
      // The tint's channels last to first, then the grey: the order of the datasets so far
      // (core/README.md, random draws).
      cv::Vec3f tint;
      for (int k = 2; k >= 0; --k) tint[k] = uniform(rng, -8, 8);
      coarse.at<cv::Vec3f>(y, x) = cv::Vec3f::all(uniform(rng, -30, 30)) + tint;
    }
  cv::Mat blotches;
  cv::resize(coarse, blotches, size, 0, 0, cv::INTER_CUBIC);
  cv::Mat out(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y) {
    const float a = size.height > 1 ? static_cast<float>(y) / (size.height - 1) : 0.0f;
    for (int x = 0; x < size.width; ++x) {
      const cv::Vec3f c = (1 - a) * top + a * bottom + blotches.at<cv::Vec3f>(y, x);
      out.at<cv::Vec3b>(y, x) =
          cv::Vec3b(cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]),
                    cv::saturate_cast<uchar>(c[2]));
    }
  }
  return out;
}

// The camera for the drawn angles: landmarks' box framed as the config asks, with jitter.
WeakPerspective frame_camera(const FaceModel& model, const Eigen::Matrix3Xf& vertices,
                             const Eigen::Vector3f& angles, const SynthConfig& c, Rng& rng) {
  WeakPerspective p =
      WeakPerspective::from_angles(1.0f, angles[0], angles[1], angles[2], Eigen::Vector2f::Zero());
  const ProjectedModel unit = project_model(model, vertices, p);
  const cv::Rect2f box = landmark_roi(unit.fps, unit.nfps);
  const float side = static_cast<float>(std::min(c.image.width, c.image.height));
  p.scale = c.face_fraction * side / std::max({box.width, box.height, 1e-6f}) *
            (1.0f + uniform(rng, -c.scale_jitter, c.scale_jitter));
  const Eigen::Vector2f box_centre(box.x + 0.5f * box.width, box.y + 0.5f * box.height);
  // y before x: the order of the datasets so far (core/README.md, random draws).
  const float shift_y = uniform(rng, -c.translation_jitter, c.translation_jitter) * side;
  const float shift_x = uniform(rng, -c.translation_jitter, c.translation_jitter) * side;
  const Eigen::Vector2f shift(shift_x, shift_y);
  const Eigen::Vector2f image_centre(0.5f * (c.image.width - 1), 0.5f * (c.image.height - 1));
  p.translation = image_centre + shift - p.scale * box_centre;
  return p;
}

template <int N>
Visibility<N> visibility(const std::array<bool, N>& self, const Eigen::Matrix2Xf& points,
                         const std::vector<Occluder>& occluders) {
  return {self, under_occluders<N>(points, occluders)};
}

template <int N>
std::vector<bool> hidden(const Visibility<N>& v) {
  std::vector<bool> h(N);
  for (int i = 0; i < N; ++i) h[i] = !v.visible(i);
  return h;
}

}  // namespace

void validate(const SynthConfig& c) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("synthetic world: " + what);
  };
  require(c.image.width >= 16 && c.image.height >= 16, "the image must be at least 16x16");
  require(c.maps.width >= 4 && c.maps.height >= 4, "the maps must be at least 4x4");
  require(!c.pose.yaw_max || (*c.pose.yaw_max >= 0 && *c.pose.yaw_max <= 90),
          "yaw_max must be in [0, 90]");
  require(c.pose.pitch_max >= 0 && c.pose.pitch_max <= 90, "pitch_max must be in [0, 90]");
  require(c.pose.roll_max >= 0 && c.pose.roll_max <= 180, "roll_max must be in [0, 180]");
  require(!c.pose.fixed || c.pose.fixed->allFinite(), "the fixed pose must be finite");
  require(c.face_fraction > 0 && c.face_fraction <= 1.5f, "face_fraction must be in (0, 1.5]");
  require(c.scale_jitter >= 0 && c.scale_jitter < 1, "scale_jitter must be in [0, 1)");
  require(c.translation_jitter >= 0 && c.translation_jitter < 0.5f,
          "translation_jitter must be in [0, 0.5)");
  require(!c.occlusion_levels.empty(), "give at least one occlusion level");
  for (float l : c.occlusion_levels)
    require(l >= 0 && l <= 1, "occlusion levels must be in [0, 1]");
  require(c.occluders >= 0 && c.occluders <= 16, "occluders must be in [0, 16]");
  require(c.occluder_aspect_max >= 1, "occluder_aspect_max must be at least 1");
  require(c.shape_truncation >= 0 && c.expression_sigma >= 0,
          "shape_truncation and expression_sigma must be >= 0");
}

SynthConfig for_model(SynthConfig config, const FaceModel& model) {
  if (!config.pose.yaw_max) config.pose.yaw_max = yaw_limit(model, config.pose.pitch_max);
  return config;
}

Sample synthesize(const FaceModel& model, const std::string& model_ref, const SynthConfig& c,
                  uint64_t seed, int index) {
  validate(c);
  if (!c.pose.fixed && !c.pose.yaw_max)
    return synthesize(model, model_ref, for_model(c, model), seed, index);
  Rng rng(sample_seed(seed, index));
  Eigen::Vector3f angles;
  if (c.pose.fixed) {
    angles = *c.pose.fixed;
  } else {  // roll, pitch, yaw: the order of the datasets so far (core/README.md, random draws)
    angles[2] = draw_angle(rng, c.pose.kind, c.pose.roll_max);
    angles[1] = draw_angle(rng, c.pose.kind, c.pose.pitch_max);
    angles[0] = draw_angle(rng, c.pose.kind, *c.pose.yaw_max);
  }
  GroundTruth truth;
  truth.model = model_ref;
  truth.identity = draw_coefficients(rng, model.identity, 1.0f, c.shape_truncation);
  truth.expression =
      draw_coefficients(rng, model.expression, c.expression_sigma, 2 * c.expression_sigma);
  const Eigen::Matrix3Xf vertices = model.shape(truth.identity, truth.expression);
  const WeakPerspective camera = frame_camera(model, vertices, angles, c, rng);
  truth.pose = PoseTruth{camera, angles[0], angles[1], angles[2]};

  RenderOptions ro;
  ro.size = c.image;
  ro.background = make_background(c.image, rng);
  const float tone = uniform(rng, 0, 1);  // light to dark skin
  ro.albedo = (1 - tone) * Eigen::Vector3f(0.93f, 0.78f, 0.68f) +
              tone * Eigen::Vector3f(0.42f, 0.28f, 0.2f);
  // y before x: the order of the datasets so far (core/README.md, random draws).
  const float light_y = uniform(rng, -0.2f, 0.7f);
  ro.light = Eigen::Vector3f(uniform(rng, -0.6f, 0.6f), light_y, 1.0f);
  const RenderedFace render = render_face(vertices, model.triangles, model.color, camera, ro);
  const ProjectedModel projected = project_model(model, vertices, camera, &render);
  truth.fps = projected.fps;
  truth.nfps = projected.nfps;

  Sample s;
  char id[16];
  std::snprintf(id, sizeof id, "%06d", index);
  s.id = id;
  s.roi = landmark_roi(truth.fps, truth.nfps);
  const float level = c.occlusion_levels[std::uniform_int_distribution<size_t>(
      0, c.occlusion_levels.size() - 1)(rng)];
  truth.occluders = place_occluders(s.roi, level, {c.occluders, c.occluder_aspect_max}, rng);
  s.image = render.image.clone();
  for (const Occluder& o : truth.occluders) draw_occluder(s.image, render.image, o, rng);
  truth.fp_visibility = visibility<kNumFPs>(projected.fp_self_occluded, truth.fps, truth.occluders);
  truth.nfp_visibility =
      visibility<kNumNFPs>(projected.nfp_self_occluded, truth.nfps, truth.occluders);

  const Eigen::Matrix<float, 2, 3> to_image = covering_transform(c.maps, c.image);
  s.fp_maps = simulate_fp_maps(c.detector, {truth.fps, hidden(*truth.fp_visibility), {}}, c.maps,
                               to_image, rng);
  s.nfp_maps = simulate_nfp_maps(
      c.detector, {truth.nfps, hidden(*truth.nfp_visibility), nfp_tangents(truth.nfps)}, c.maps,
      to_image, rng);
  s.truth = std::move(truth);
  nlohmann::json provenance = {
      {"generator", "shr synth"}, {"seed", seed},
      {"index", index},           {"model", model_ref},
      {"occlusion_level", level}, {"config", nlohmann::json::parse(config_json(c))}};
  s.provenance = provenance.dump();
  return s;
}

std::string config_json(const SynthConfig& c) {
  nlohmann::json j = {
      {"image", {c.image.width, c.image.height}},
      {"maps", {c.maps.width, c.maps.height}},
      {"pose",
       {{"distribution", c.pose.kind == PoseDistribution::Kind::Uniform ? "uniform" : "normal"},
        {"yaw_max", c.pose.yaw_max ? nlohmann::json(*c.pose.yaw_max) : nlohmann::json("model")},
        {"pitch_max", c.pose.pitch_max},
        {"roll_max", c.pose.roll_max}}},
      {"face_fraction", c.face_fraction},
      {"scale_jitter", c.scale_jitter},
      {"translation_jitter", c.translation_jitter},
      {"shape_truncation", c.shape_truncation},
      {"expression_sigma", c.expression_sigma},
      {"occlusion_levels", c.occlusion_levels},
      {"occluders", c.occluders},
      {"occluder_aspect_max", c.occluder_aspect_max},
      {"detector", nlohmann::json::parse(detector_json(c.detector))}};
  if (c.pose.fixed)
    j["pose"]["fixed"] = {(*c.pose.fixed)[0], (*c.pose.fixed)[1], (*c.pose.fixed)[2]};
  return j.dump();
}

}  // namespace shr
