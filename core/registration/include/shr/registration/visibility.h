// Visibility inference (Section 3.2): a binary maximum-likelihood classifier on the features
// (f1, f2) of each FP's confidence map, and the detector-specific ζ per landmark: a landmark
// is taken as occluded only when p(occluded) > ζ · p(visible).
//
// Class likelihoods are 2D Gaussians over (f1, f2), fitted per class on training maps;
// t2 (f2's threshold) is chosen by a line search over [0.05, 0.95] for the best training
// accuracy.
//
// ζ_k: the paper chooses it by a line search maximising φ_ṽ − φ_v, the mean error of FP-net's
// prediction when judged occluded minus when judged visible. That gap is largest at the
// search's ends (a handful of maps judged occluded, or all but a handful), so it chose ζ at
// the grid's bounds on real maps (one FP judged occluded on nearly every clean face, eight
// never). Here ζ_k minimises what the decision costs instead: the mean error of FP-net+SHR's
// FP k on the training maps, which is FP-net's error where FP k is judged visible and the
// registered model's error where it is judged occluded (that error estimated by the pose fitted
// to the other truly visible detections, leave-one-out: what the replacement is when visibility
// is right). ζ is searched on a log grid inside [zeta_min, zeta_max]; among equal costs the one
// nearest 1 (the plain likelihood ratio) wins, so a flat cost does not drift to a bound.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shr/data/map_peak.h"
#include "shr/data/sample.h"
#include "shr/registration/visibility_features.h"

namespace shr {

struct Gaussian2 {
  Eigen::Vector2f mean = Eigen::Vector2f::Zero();
  Eigen::Matrix2f covariance = Eigen::Matrix2f::Identity();
  float log_density(const Eigen::Vector2f& x) const;
};

struct VisibilityModel {
  float epsilon1 = kEpsilon1;
  float t2 = 0.3f;
  Gaussian2 visible, occluded;
  std::array<float, kNumFPs> zeta;
  VisibilityModel() { zeta.fill(1.0f); }
};

struct VisibilityResult {
  std::array<bool, kNumFPs> visible{};
  std::array<float, kNumFPs> occlusion_ratio{};  // p(occluded) / p(visible)
  std::array<VisibilityFeatures, kNumFPs> features{};
};

// Throws std::invalid_argument when the maps are not 19 valid maps.
VisibilityResult infer_visibility(const VisibilityModel& model, const ConfidenceMaps& fp_maps);

// How well "occluded" is decided: precision and recall of the occluded class.
struct OcclusionDecisions {
  int true_positive = 0, false_positive = 0, false_negative = 0, true_negative = 0;
  void add(bool judged_occluded, bool occluded);
  OcclusionDecisions& operator+=(const OcclusionDecisions& o);
  int errors() const { return false_positive + false_negative; }
  std::optional<float> precision() const;  // none when nothing was judged occluded
  std::optional<float> recall() const;     // none when nothing was occluded
  float accuracy() const;
};

struct VisibilityTraining {
  float test_fraction = 0.2f;  // the last fraction of the samples, held out for the report
  float zeta_min = 0.1f, zeta_max = 10.0f;  // ζ's bounds (see above)
  // The 3D FPs (3 x 19) of the model a sample is registered with: the replacement's error.
  std::function<Eigen::Matrix3Xf(const Sample&)> model_fps;
};

// The FPs' mean error over ω on a set of maps: FP-net's; with the replacement (leave-one-out,
// as above) where judged occluded, by the learned ζ and by ζ = 1; and where truly occluded (an
// oracle's visibility).
struct ReplacementErrors {
  float fp_net = 0, replaced = 0, replaced_ml = 0, oracle = 0;
};

struct VisibilityReport {
  int training_maps = 0, test_maps = 0;
  float training_accuracy = 0, test_accuracy = 0;  // with the learned ζ
  float test_accuracy_ml = 0;                      // ζ = 1: the plain ML classifier
  float occluded_fraction = 0;                     // of the test maps: chance is max(p, 1 - p)
  std::array<OcclusionDecisions, kNumFPs> test_decisions;  // per FP, with the learned ζ
  ReplacementErrors training_errors, test_errors;
};

// Trains on samples with maps and visibility ground truth. Throws std::invalid_argument when
// there are no such samples, one class never occurs, or the settings are invalid. The same as
// fit_visibility on each sample's observe_visibility.
VisibilityModel train_visibility(const std::vector<Sample>& samples,
                                 const VisibilityTraining& settings,
                                 VisibilityReport* report = nullptr);

// t2's candidates: 0.05, 0.10, ..., 0.95.
inline constexpr int kVisibilityT2Steps = 19;

// What training needs of one FP's map of one sample; computed from the sample alone, so that a
// dataset's samples can be observed one at a time (not held at once) and in shards.
struct VisibilityObservation {
  int fp = 0;
  bool occluded = false;
  float nme = 0;       // FP-net's prediction (the map's maximum), over ω
  float replaced = 0;  // the model's projection fitted to the other visible detections
  float f1 = 0;
  std::array<float, kVisibilityT2Steps> f2{};  // per t2 candidate
};

// The 19 observations of a sample with H_a and visibility ground truth, in FP order; none for
// another sample. Throws std::invalid_argument when settings.model_fps is missing.
std::vector<VisibilityObservation> observe_visibility(const Sample& sample,
                                                      const VisibilityTraining& settings);

// train_visibility on the samples' observations, in the samples' order (the first
// 1 - test_fraction of them train; those without observations are not counted).
VisibilityModel fit_visibility(const std::vector<std::vector<VisibilityObservation>>& samples,
                               const VisibilityTraining& settings,
                               VisibilityReport* report = nullptr);

void save_visibility_model(const VisibilityModel& model, const std::string& path);
// Throws std::runtime_error naming the file and the field.
VisibilityModel load_visibility_model(const std::string& path);
// assets/visibility/default.json (trained on the synthetic world; see assets/README.md).
VisibilityModel default_visibility_model();

// The classifier is detector specific (the paper's ζ): the maps of a network run record the
// visibility model trained on that network's maps in the sample's provenance,
// {"maps": {"visibility": PATH, ...}}. This is that model (loaded once per path), or null when
// the provenance names none. Throws std::runtime_error when the named file does not load.
std::shared_ptr<const VisibilityModel> maps_visibility_model(const Sample& sample);

// FP-net's prediction of each FP (x_a): the peak of its map, in image pixels (2 x 19).
Eigen::Matrix2Xf detected_fps(const ConfidenceMaps& fp_maps, const PeakDecoding& decoding = {});

}  // namespace shr
