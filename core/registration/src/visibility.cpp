#include "shr/registration/visibility.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "shr/common/asset_dir.h"
#include "shr/common/json_file.h"
#include "shr/common/load_once.h"
#include "shr/model/weak_perspective.h"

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

// One training observation: a map's features at every t2 of the search, its label, FP-net's
// error on it, and the replacement's (for ζ).
using Observation = VisibilityObservation;
constexpr int kT2Steps = kVisibilityT2Steps;
float t2_candidate(int i) { return 0.05f * (i + 1); }

float ratio(const VisibilityModel& m, const VisibilityFeatures& f) {
  const Eigen::Vector2f x(f.f1, f.f2);
  return std::exp(std::clamp(m.occluded.log_density(x) - m.visible.log_density(x), -60.0f, 60.0f));
}

// FP k projected by the pose fitted to the detections of the FPs in `use` but k; nullopt when
// they are too few or degenerate.
std::optional<Eigen::Vector2f> leave_one_out(const Eigen::Matrix2Xf& detected,
                                             const Eigen::Matrix3Xf& model_fps,
                                             std::array<bool, kNumFPs> use, int k) {
  use[k] = false;
  Eigen::Matrix2Xf x(2, kNumFPs);
  Eigen::Matrix3Xf y(3, kNumFPs);
  int n = 0;
  for (int i = 0; i < kNumFPs; ++i)
    if (use[i]) x.col(n) = detected.col(i), y.col(n++) = model_fps.col(i);
  try {
    return fit_weak_perspective(x.leftCols(n), y.leftCols(n)).project(model_fps.col(k));
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

// Where FP k would be put if judged occluded: the fit to the truly visible FPs, else to all.
Eigen::Vector2f replacement(const Eigen::Matrix2Xf& detected, const Eigen::Matrix3Xf& model_fps,
                            const Visibility<kNumFPs>& truth, int k) {
  std::array<bool, kNumFPs> use;
  for (int i = 0; i < kNumFPs; ++i) use[i] = truth.visible(i);
  if (const auto p = leave_one_out(detected, model_fps, use, k)) return *p;
  use.fill(true);
  if (const auto p = leave_one_out(detected, model_fps, use, k)) return *p;
  return detected.col(k);
}

bool judged_occluded(const VisibilityModel& m, const Observation& o, int t, bool use_zeta) {
  return ratio(m, {o.f1, o.f2[t]}) > (use_zeta ? m.zeta[o.fp] : 1.0f);
}

float accuracy(const VisibilityModel& m, const std::vector<Observation>& obs, int t,
               bool use_zeta) {
  int right = 0;
  for (const Observation& o : obs) right += judged_occluded(m, o, t, use_zeta) == o.occluded;
  return obs.empty() ? 0.0f : static_cast<float>(right) / static_cast<float>(obs.size());
}

void fit_classes(VisibilityModel& m, const std::vector<Observation>& obs, int t) {
  std::vector<Eigen::Vector2f> vis, occ;
  for (const Observation& o : obs) (o.occluded ? occ : vis).emplace_back(o.f1, o.f2[t]);
  m.visible = fit_gaussian(vis);
  m.occluded = fit_gaussian(occ);
}

// ζ_k minimising FP k's mean error with the replacement where judged occluded (visibility.h).
float line_search_zeta(const VisibilityModel& m, const std::vector<Observation>& obs, int k,
                       int t, const VisibilityTraining& settings) {
  constexpr int kSteps = 40;
  const float lo = std::log10(settings.zeta_min), hi = std::log10(settings.zeta_max);
  float best_zeta = std::clamp(1.0f, settings.zeta_min, settings.zeta_max);
  double best_cost = std::numeric_limits<double>::infinity();
  for (int step = 0; step <= kSteps; ++step) {
    const float zeta = std::pow(10.0f, lo + (hi - lo) * step / kSteps);
    double cost = 0;
    for (const Observation& o : obs)
      if (o.fp == k) cost += ratio(m, {o.f1, o.f2[t]}) > zeta ? o.replaced : o.nme;
    const bool nearer_one = std::abs(std::log(zeta)) < std::abs(std::log(best_zeta));
    if (cost < best_cost - 1e-9 || (cost <= best_cost + 1e-9 && nearer_one))
      best_cost = std::min(best_cost, cost), best_zeta = zeta;
  }
  return best_zeta;
}

void check(const VisibilityTraining& s) {
  if (!(s.test_fraction >= 0 && s.test_fraction < 1))
    throw std::invalid_argument("visibility training: the test fraction must be in [0, 1)");
  if (!(s.zeta_min > 0 && s.zeta_min <= s.zeta_max && std::isfinite(s.zeta_max)))
    throw std::invalid_argument("visibility training: zeta's bounds must satisfy 0 < min <= max");
}

void check_model_fps(const VisibilityTraining& s) {
  if (!s.model_fps)
    throw std::invalid_argument("visibility training: the registration model's FPs are needed");
}

ReplacementErrors replacement_errors(const VisibilityModel& m, const std::vector<Observation>& obs,
                                     int t) {
  double fp_net = 0, replaced = 0, replaced_ml = 0, oracle = 0;
  for (const Observation& o : obs) {
    fp_net += o.nme;
    replaced += judged_occluded(m, o, t, true) ? o.replaced : o.nme;
    replaced_ml += judged_occluded(m, o, t, false) ? o.replaced : o.nme;
    oracle += o.occluded ? o.replaced : o.nme;
  }
  const double n = static_cast<double>(std::max<size_t>(1, obs.size()));
  return {static_cast<float>(fp_net / n), static_cast<float>(replaced / n),
          static_cast<float>(replaced_ml / n), static_cast<float>(oracle / n)};
}

void fill_report(const VisibilityModel& m, const std::vector<Observation>& train,
                 const std::vector<Observation>& test, int t, VisibilityReport& r) {
  r.training_maps = static_cast<int>(train.size());
  r.test_maps = static_cast<int>(test.size());
  r.training_accuracy = accuracy(m, train, t, true);
  r.test_accuracy = accuracy(m, test, t, true);
  r.test_accuracy_ml = accuracy(m, test, t, false);
  int occluded = 0;
  for (const Observation& o : test) {
    r.test_decisions[o.fp].add(judged_occluded(m, o, t, true), o.occluded);
    occluded += o.occluded;
  }
  r.occluded_fraction =
      test.empty() ? 0.0f : static_cast<float>(occluded) / static_cast<float>(test.size());
  r.training_errors = replacement_errors(m, train, t);
  r.test_errors = replacement_errors(m, test, t);
}

}  // namespace

float Gaussian2::log_density(const Eigen::Vector2f& x) const {
  const Eigen::Vector2f d = x - mean;
  return -0.5f * (d.dot(covariance.inverse() * d) +
                  std::log(std::max(1e-30f, covariance.determinant()))) -
         std::log(2.0f * static_cast<float>(M_PI));
}

Eigen::Matrix2Xf detected_fps(const ConfidenceMaps& fp_maps, const PeakDecoding& decoding) {
  return map_peaks(fp_maps, decoding);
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

void OcclusionDecisions::add(bool judged_occluded, bool occluded) {
  (judged_occluded ? (occluded ? true_positive : false_positive)
                   : (occluded ? false_negative : true_negative))++;
}

OcclusionDecisions& OcclusionDecisions::operator+=(const OcclusionDecisions& o) {
  true_positive += o.true_positive, false_positive += o.false_positive;
  false_negative += o.false_negative, true_negative += o.true_negative;
  return *this;
}

std::optional<float> OcclusionDecisions::precision() const {
  const int judged = true_positive + false_positive;
  if (!judged) return std::nullopt;
  return static_cast<float>(true_positive) / static_cast<float>(judged);
}

std::optional<float> OcclusionDecisions::recall() const {
  const int occluded = true_positive + false_negative;
  if (!occluded) return std::nullopt;
  return static_cast<float>(true_positive) / static_cast<float>(occluded);
}

float OcclusionDecisions::accuracy() const {
  const int n = true_positive + false_positive + false_negative + true_negative;
  return n ? static_cast<float>(true_positive + true_negative) / static_cast<float>(n) : 0.0f;
}

std::vector<VisibilityObservation> observe_visibility(const Sample& s,
                                                      const VisibilityTraining& settings) {
  check_model_fps(settings);
  if (!s.fp_maps || !s.truth || !s.truth->fp_visibility) return {};
  const Eigen::Matrix2Xf predicted = detected_fps(*s.fp_maps);
  const Eigen::Matrix3Xf model_fps = settings.model_fps(s);
  const Visibility<kNumFPs>& truth = *s.truth->fp_visibility;
  const float omega = std::max(1e-6f, s.omega());
  std::vector<Observation> out;
  for (int k = 0; k < kNumFPs; ++k) {
    Observation o;
    o.fp = k;
    o.occluded = !truth.visible(k);
    o.nme = (predicted.col(k) - s.truth->fps.col(k)).norm() / omega;
    o.replaced = (replacement(predicted, model_fps, truth, k) - s.truth->fps.col(k)).norm() / omega;
    const cv::Mat& map = s.fp_maps->maps[k];
    o.f1 = visibility_features(map, 1.0f).f1;
    for (int t = 0; t < kT2Steps; ++t) o.f2[t] = visibility_features(map, t2_candidate(t)).f2;
    out.push_back(o);
  }
  return out;
}

VisibilityModel fit_visibility(const std::vector<std::vector<VisibilityObservation>>& samples,
                               const VisibilityTraining& settings, VisibilityReport* report) {
  check(settings);
  std::vector<const std::vector<Observation>*> usable;
  for (const auto& s : samples)
    if (!s.empty()) usable.push_back(&s);
  if (usable.size() < 2) {
    throw std::invalid_argument(
        "visibility training needs samples with H_a and visibility ground truth");
  }
  const size_t split = std::clamp<size_t>(
      static_cast<size_t>(std::lround((1.0f - settings.test_fraction) * usable.size())), 1,
      usable.size());
  std::vector<Observation> train, test;
  for (size_t i = 0; i < usable.size(); ++i)
    (i < split ? train : test).insert((i < split ? train : test).end(), usable[i]->begin(), usable[i]->end());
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
  for (int k = 0; k < kNumFPs; ++k)
    best.zeta[k] = line_search_zeta(best, train, k, best_t, settings);
  if (report) fill_report(best, train, test, best_t, *report);
  return best;
}

VisibilityModel train_visibility(const std::vector<Sample>& samples,
                                 const VisibilityTraining& settings, VisibilityReport* report) {
  check_model_fps(settings);
  check(settings);
  std::vector<std::vector<VisibilityObservation>> observed;
  for (const Sample& s : samples) observed.push_back(observe_visibility(s, settings));
  return fit_visibility(observed, settings, report);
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
