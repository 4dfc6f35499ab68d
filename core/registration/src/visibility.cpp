#include "shr/registration/visibility.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "shr/common/asset_dir.h"
#include "shr/common/json_file.h"
#include "shr/common/load_once.h"

namespace shr {

namespace {

using nlohmann::json;

Gaussian2 fit_gaussian(const std::vector<Eigen::Vector2f>& x) {
  Gaussian2 g;
  for (const auto& v : x) g.mean += v;
  g.mean /= static_cast<float>(x.size());
  g.covariance.setZero();
  for (const auto& v : x) g.covariance += (v - g.mean) * (v - g.mean).transpose();
  g.covariance /= static_cast<float>(std::max<size_t>(1, x.size() - 1));
  g.covariance += 1e-8f * Eigen::Matrix2f::Identity();  // features can be constant
  return g;
}

// One training observation: a map's features at every t2 of the search, its label, and
// FP-net's error on it (for ζ).
struct Observation {
  int fp = 0;
  bool occluded = false;
  float nme = 0;
  float f1 = 0;
  std::vector<float> f2;  // per t2 candidate
};

constexpr int kT2Steps = 19;  // 0.05, 0.10, ..., 0.95
float t2_candidate(int i) { return 0.05f * (i + 1); }

float ratio(const VisibilityModel& m, const VisibilityFeatures& f) {
  const Eigen::Vector2f x(f.f1, f.f2);
  return std::exp(std::clamp(m.occluded.log_density(x) - m.visible.log_density(x), -60.0f, 60.0f));
}

std::vector<Observation> observe(const std::vector<Sample>& samples, size_t begin, size_t end) {
  std::vector<Observation> out;
  for (size_t i = begin; i < end; ++i) {
    const Sample& s = samples[i];
    const Eigen::Matrix2Xf predicted = detected_fps(*s.fp_maps);
    for (int k = 0; k < kNumFPs; ++k) {
      Observation o;
      o.fp = k;
      o.occluded = !s.truth->fp_visibility->visible(k);
      o.nme = (predicted.col(k) - s.truth->fps.col(k)).norm() / std::max(1e-6f, s.omega());
      const cv::Mat& map = s.fp_maps->maps[k];
      o.f1 = visibility_features(map, 1.0f).f1;
      for (int t = 0; t < kT2Steps; ++t)
        o.f2.push_back(visibility_features(map, t2_candidate(t)).f2);
      out.push_back(std::move(o));
    }
  }
  return out;
}

float accuracy(const VisibilityModel& m, const std::vector<Observation>& obs, int t,
               bool use_zeta) {
  int right = 0;
  for (const Observation& o : obs) {
    const float r = ratio(m, {o.f1, o.f2[t]});
    right += (r > (use_zeta ? m.zeta[o.fp] : 1.0f)) == o.occluded;
  }
  return obs.empty() ? 0.0f : static_cast<float>(right) / static_cast<float>(obs.size());
}

void fit_classes(VisibilityModel& m, const std::vector<Observation>& obs, int t) {
  std::vector<Eigen::Vector2f> vis, occ;
  for (const Observation& o : obs) (o.occluded ? occ : vis).emplace_back(o.f1, o.f2[t]);
  m.visible = fit_gaussian(vis);
  m.occluded = fit_gaussian(occ);
}

// ζ_k maximising φ_ṽ − φ_v over 10^[-2, 2].
float line_search_zeta(const VisibilityModel& m, const std::vector<Observation>& obs, int k,
                       int t) {
  float best_zeta = 1.0f, best_gap = -std::numeric_limits<float>::infinity();
  for (int step = 0; step <= 40; ++step) {
    const float zeta = std::pow(10.0f, -2.0f + 0.1f * step);
    double sum_v = 0, sum_o = 0;
    int n_v = 0, n_o = 0;
    for (const Observation& o : obs) {
      if (o.fp != k) continue;
      if (ratio(m, {o.f1, o.f2[t]}) > zeta) {
        sum_o += o.nme, ++n_o;
      } else {
        sum_v += o.nme, ++n_v;
      }
    }
    if (!n_v || !n_o) continue;
    const float gap = static_cast<float>(sum_o / n_o - sum_v / n_v);
    if (gap > best_gap) best_gap = gap, best_zeta = zeta;
  }
  return best_zeta;
}

}  // namespace

float Gaussian2::log_density(const Eigen::Vector2f& x) const {
  const Eigen::Vector2f d = x - mean;
  return -0.5f * (d.dot(covariance.inverse() * d) +
                  std::log(std::max(1e-30f, covariance.determinant()))) -
         std::log(2.0f * static_cast<float>(M_PI));
}

Eigen::Matrix2Xf detected_fps(const ConfidenceMaps& fp_maps) {
  Eigen::Matrix2Xf out(2, fp_maps.count());
  for (int k = 0; k < fp_maps.count(); ++k) {
    cv::Point p;
    cv::minMaxLoc(fp_maps.maps[k], nullptr, nullptr, nullptr, &p);
    out.col(k) =
        fp_maps.to_image(Eigen::Vector2f(static_cast<float>(p.x), static_cast<float>(p.y)));
  }
  return out;
}

VisibilityResult infer_visibility(const VisibilityModel& m, const ConfidenceMaps& fp_maps) {
  fp_maps.validate("visibility inference", kNumFPs);
  VisibilityResult r;
  for (int k = 0; k < kNumFPs; ++k) {
    r.features[k] = visibility_features(fp_maps.maps[k], m.t2, m.epsilon1);
    r.occlusion_ratio[k] = ratio(m, r.features[k]);
    r.visible[k] = !(r.occlusion_ratio[k] > m.zeta[k]);
  }
  return r;
}

VisibilityModel train_visibility(const std::vector<Sample>& samples, float test_fraction,
                                 VisibilityReport* report) {
  std::vector<Sample> usable;
  for (const Sample& s : samples) {
    if (s.fp_maps && s.truth && s.truth->fp_visibility) usable.push_back(s);
  }
  if (usable.size() < 2) {
    throw std::invalid_argument(
        "visibility training needs samples with H_a and visibility ground truth");
  }
  const size_t split = std::clamp<size_t>(
      static_cast<size_t>(std::lround((1.0f - test_fraction) * usable.size())), 1, usable.size());
  const std::vector<Observation> train = observe(usable, 0, split),
                                 test = observe(usable, split, usable.size());
  const auto occluded =
      std::count_if(train.begin(), train.end(), [](const Observation& o) { return o.occluded; });
  if (occluded == 0 || occluded == static_cast<long>(train.size())) {
    throw std::invalid_argument("visibility training: the training maps are all of one class");
  }
  VisibilityModel best;
  float best_accuracy = -1;
  int best_t = 0;
  for (int t = 0; t < kT2Steps; ++t) {
    VisibilityModel m;
    m.t2 = t2_candidate(t);
    fit_classes(m, train, t);
    const float a = accuracy(m, train, t, false);
    if (a > best_accuracy) best_accuracy = a, best = m, best_t = t;
  }
  for (int k = 0; k < kNumFPs; ++k) best.zeta[k] = line_search_zeta(best, train, k, best_t);
  if (report) {
    report->training_maps = static_cast<int>(train.size());
    report->test_maps = static_cast<int>(test.size());
    report->training_accuracy = accuracy(best, train, best_t, true);
    report->test_accuracy = accuracy(best, test, best_t, true);
    report->test_accuracy_ml = accuracy(best, test, best_t, false);
    const auto test_occluded =
        std::count_if(test.begin(), test.end(), [](const Observation& o) { return o.occluded; });
    report->occluded_fraction =
        test.empty() ? 0.0f : static_cast<float>(test_occluded) / static_cast<float>(test.size());
  }
  return best;
}

void save_visibility_model(const VisibilityModel& m, const std::string& path) {
  const auto gaussian = [](const Gaussian2& g) {
    return json{
        {"mean", {g.mean.x(), g.mean.y()}},
        {"covariance",
         {{g.covariance(0, 0), g.covariance(0, 1)}, {g.covariance(1, 0), g.covariance(1, 1)}}}};
  };
  const json doc = {{"format", "shr-visibility"},
                    {"version", 1},
                    {"features", "f1, f2 (paper Section 3.2)"},
                    {"epsilon1", m.epsilon1},
                    {"t2", m.t2},
                    {"visible", gaussian(m.visible)},
                    {"occluded", gaussian(m.occluded)},
                    {"zeta", m.zeta}};
  write_json_file(path, doc, 1);
}

VisibilityModel load_visibility_model(const std::string& path) {
  const JsonDocument doc = read_json_file(path, "the visibility model");
  const JsonValue root = doc.root();
  check_format(root, "shr-visibility", 1);
  VisibilityModel m;
  m.epsilon1 = root.at("epsilon1").real();
  m.t2 = root.at("t2").real();
  for (auto [name, g] : {std::pair{"visible", &m.visible}, std::pair{"occluded", &m.occluded}}) {
    const JsonValue j = root.at(name);
    g->mean = j.at("mean").vector(2);
    g->covariance = j.at("covariance").matrix(2, 2);
    if (!(g->covariance.determinant() > 0)) j.at("covariance").fail("is not positive definite");
  }
  m.zeta = root.at("zeta").reals<kNumFPs>();
  return m;
}

VisibilityModel default_visibility_model() {
  return load_visibility_model(
      (std::filesystem::path(asset_dir()) / "visibility" / "default.json").string());
}

std::shared_ptr<const VisibilityModel> maps_visibility_model(const Sample& sample) {
  const std::string path = maps_provenance(sample, "visibility");
  if (path.empty()) return nullptr;
  return load_once<VisibilityModel>(path, load_visibility_model);
}

}  // namespace shr
