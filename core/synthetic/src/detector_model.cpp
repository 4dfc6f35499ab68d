#include "shr/synthetic/detector_model.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "shr/common/json_file.h"
#include "shr/common/limits.h"

namespace shr {

namespace {

float uniform(std::mt19937_64& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

Eigen::Vector2f gaussian2(std::mt19937_64& rng, float sigma) {
  std::normal_distribution<float> n(0.0f, sigma);
  return {n(rng), n(rng)};
}

// Adds amplitude * shape(offset) to the map within `radius` map pixels of the centre
// (everywhere when the radius is infinite); offsets are in map pixels.
template <typename F>
void add_response(cv::Mat& map, const Eigen::Vector2f& centre, float amplitude, F&& shape,
                  float radius = std::numeric_limits<float>::infinity()) {
  const auto lo = [&](float c) { return std::max(0, static_cast<int>(std::floor(c - radius))); };
  const auto hi = [&](float c, int n) {
    return std::min(n - 1, static_cast<int>(std::ceil(c + radius)));
  };
  const int x0 = std::isfinite(radius) ? lo(centre.x()) : 0,
            x1 = std::isfinite(radius) ? hi(centre.x(), map.cols) : map.cols - 1;
  const int y0 = std::isfinite(radius) ? lo(centre.y()) : 0,
            y1 = std::isfinite(radius) ? hi(centre.y(), map.rows) : map.rows - 1;
  for (int y = y0; y <= y1; ++y) {
    float* row = map.ptr<float>(y);
    for (int x = x0; x <= x1; ++x) {
      row[x] += amplitude * shape(Eigen::Vector2f(x - centre.x(), y - centre.y()));
    }
  }
}

void add_gaussian(cv::Mat& map, const Eigen::Vector2f& centre, float amplitude, float sigma) {
  const float k = -0.5f / (sigma * sigma);
  // Beyond 4 sigma a Gaussian is below 3.4e-4 of its peak: not worth computing.
  add_response(
      map, centre, amplitude,
      [k](const Eigen::Vector2f& d) { return std::exp(k * d.squaredNorm()); }, 4.0f * sigma);
}

// Faint blobs and pixel noise, then clipped to [0, 1] as a sigmoid output would be.
void add_clutter_and_clip(const DetectorModel& m, cv::Mat& map, std::mt19937_64& rng) {
  for (int b = 0; b < m.clutter_blobs; ++b) {
    // y before x: the order of the datasets so far (core/README.md, random draws).
    const float y = uniform(rng, 0, static_cast<float>(map.rows - 1));
    const float x = uniform(rng, 0, static_cast<float>(map.cols - 1));
    const Eigen::Vector2f at(x, y);
    add_gaussian(map, at, uniform(rng, 0, m.clutter_amplitude), m.clutter_sigma);
  }
  std::normal_distribution<float> noise(0.0f, m.pixel_noise);
  for (int y = 0; y < map.rows; ++y) {
    float* row = map.ptr<float>(y);
    for (int x = 0; x < map.cols; ++x)
      row[x] = std::clamp(row[x] + std::abs(noise(rng)), 0.0f, 1.0f);
  }
}

ConfidenceMaps empty_maps(int count, const cv::Size& size,
                          const Eigen::Matrix<float, 2, 3>& map_to_image) {
  ConfidenceMaps maps;
  maps.map_to_image = map_to_image;
  for (int k = 0; k < count; ++k) maps.maps.push_back(cv::Mat::zeros(size, CV_32F));
  return maps;
}

// Every float parameter by name: one table for reading and writing them.
struct Parameter {
  const char* name;
  float DetectorModel::*member;
};
constexpr Parameter kParameters[] = {
    {"visible_amplitude", &DetectorModel::visible_amplitude},
    {"visible_amplitude_jitter", &DetectorModel::visible_amplitude_jitter},
    {"visible_sigma", &DetectorModel::visible_sigma},
    {"localisation_noise", &DetectorModel::localisation_noise},
    {"weak_visible_probability", &DetectorModel::weak_visible_probability},
    {"weak_visible_amplitude", &DetectorModel::weak_visible_amplitude},
    {"weak_visible_sigma", &DetectorModel::weak_visible_sigma},
    {"occluded_amplitude", &DetectorModel::occluded_amplitude},
    {"occluded_amplitude_jitter", &DetectorModel::occluded_amplitude_jitter},
    {"occluded_sigma", &DetectorModel::occluded_sigma},
    {"occluded_displacement", &DetectorModel::occluded_displacement},
    {"occluded_tail", &DetectorModel::occluded_tail},
    {"occluded_tail_gamma", &DetectorModel::occluded_tail_gamma},
    {"see_through_probability", &DetectorModel::see_through_probability},
    {"see_through_amplitude", &DetectorModel::see_through_amplitude},
    {"nfp_amplitude", &DetectorModel::nfp_amplitude},
    {"nfp_amplitude_jitter", &DetectorModel::nfp_amplitude_jitter},
    {"nfp_sigma_along", &DetectorModel::nfp_sigma_along},
    {"nfp_sigma_across", &DetectorModel::nfp_sigma_across},
    {"nfp_localisation_noise", &DetectorModel::nfp_localisation_noise},
    {"nfp_hidden_fade", &DetectorModel::nfp_hidden_fade},
    {"nfp_hidden_spread", &DetectorModel::nfp_hidden_spread},
    {"nfp_hidden_displacement", &DetectorModel::nfp_hidden_displacement},
    {"clutter_amplitude", &DetectorModel::clutter_amplitude},
    {"clutter_sigma", &DetectorModel::clutter_sigma},
    {"pixel_noise", &DetectorModel::pixel_noise},
};

}  // namespace

std::string detector_json(const DetectorModel& model) {
  nlohmann::json j;
  for (const Parameter& p : kParameters) j[p.name] = model.*p.member;
  j["clutter_blobs"] = model.clutter_blobs;
  return j.dump();
}

void apply_detector_json(DetectorModel& model, const std::string& json_text,
                         const std::string& where) {
  const JsonDocument doc = parse_json(json_text, where);
  const JsonValue root = doc.root();
  for (const std::string& key : root.keys()) {
    const JsonValue value = root.at(key);
    if (!(value.number() >= 0)) value.fail("must be a non-negative number");
    if (key == "clutter_blobs") {
      model.clutter_blobs = value.integer(0, limits::kMaxClutterBlobs);  // each a pass over the map
      continue;
    }
    const auto* p = std::find_if(std::begin(kParameters), std::end(kParameters),
                                 [&](const Parameter& q) { return key == q.name; });
    if (p == std::end(kParameters)) value.fail("is not a detector parameter");
    model.*p->member = value.real();
  }
}

ConfidenceMaps simulate_fp_maps(const DetectorModel& m, const DetectorInput& input,
                                const cv::Size& size,
                                const Eigen::Matrix<float, 2, 3>& map_to_image,
                                std::mt19937_64& rng) {
  ConfidenceMaps maps = empty_maps(static_cast<int>(input.points.cols()), size, map_to_image);
  for (int k = 0; k < maps.count(); ++k) {
    cv::Mat& map = maps.maps[k];
    const Eigen::Vector2f truth = maps.to_map(input.points.col(k));
    const bool hidden = input.hidden[k];
    const bool sharp = hidden ? uniform(rng, 0, 1) < m.see_through_probability : true;
    if (sharp) {
      float amplitude = uniform(rng, m.visible_amplitude - m.visible_amplitude_jitter,
                                m.visible_amplitude + m.visible_amplitude_jitter);
      float sigma = m.visible_sigma;
      if (hidden) {
        amplitude *= m.see_through_amplitude;
      } else if (uniform(rng, 0, 1) < m.weak_visible_probability) {
        amplitude *= m.weak_visible_amplitude;
        sigma *= m.weak_visible_sigma;
      }
      add_gaussian(map, truth + gaussian2(rng, m.localisation_noise), amplitude, sigma);
    } else {
      const Eigen::Vector2f mode = truth + gaussian2(rng, m.occluded_displacement);
      const float amplitude = uniform(rng, m.occluded_amplitude - m.occluded_amplitude_jitter,
                                      m.occluded_amplitude + m.occluded_amplitude_jitter);
      const float k_core = -0.5f / (m.occluded_sigma * m.occluded_sigma);
      const float inv_gamma2 = 1.0f / (m.occluded_tail_gamma * m.occluded_tail_gamma);
      add_response(map, mode, amplitude, [&](const Eigen::Vector2f& d) {
        const float r2 = d.squaredNorm();
        return (1 - m.occluded_tail) * std::exp(k_core * r2) +
               m.occluded_tail / (1 + r2 * inv_gamma2);
      });
    }
    add_clutter_and_clip(m, map, rng);
  }
  return maps;
}

ConfidenceMaps simulate_nfp_maps(const DetectorModel& m, const DetectorInput& input,
                                 const cv::Size& size,
                                 const Eigen::Matrix<float, 2, 3>& map_to_image,
                                 std::mt19937_64& rng) {
  ConfidenceMaps maps = empty_maps(static_cast<int>(input.points.cols()), size, map_to_image);
  for (int k = 0; k < maps.count(); ++k) {
    const bool hidden = input.hidden[k];
    const Eigen::Vector2f t =
        (map_to_image.leftCols<2>().inverse() * input.tangents.col(k)).normalized();
    const Eigen::Vector2f n(-t.y(), t.x());
    const float spread = hidden ? m.nfp_hidden_spread : 1.0f;
    const float along = m.nfp_sigma_along * spread, across = m.nfp_sigma_across * spread;
    float amplitude = uniform(rng, m.nfp_amplitude - m.nfp_amplitude_jitter,
                              m.nfp_amplitude + m.nfp_amplitude_jitter);
    if (hidden) amplitude *= m.nfp_hidden_fade;
    const Eigen::Vector2f centre =
        maps.to_map(input.points.col(k)) +
        gaussian2(rng, hidden ? m.nfp_hidden_displacement : m.nfp_localisation_noise);
    const float ka = -0.5f / (along * along), kc = -0.5f / (across * across);
    add_response(
        maps.maps[k], centre, amplitude,
        [&](const Eigen::Vector2f& d) {
          const float a = d.dot(t), c = d.dot(n);
          return std::exp(ka * a * a + kc * c * c);
        },
        4.0f * along);
    add_clutter_and_clip(m, maps.maps[k], rng);
  }
  return maps;
}

}  // namespace shr
