// Visibility inference (Section 3.2): a binary maximum-likelihood classifier on the features
// (f1, f2) of each FP's confidence map, and the detector-specific ζ per landmark: a landmark
// is taken as occluded only when p(occluded) > ζ · p(visible).
//
// Class likelihoods are 2D Gaussians over (f1, f2), fitted per class on training maps;
// t2 (f2's threshold) is chosen by a line search over [0.05, 0.95] for the best training
// accuracy; each ζ_k by a line search over 10^[-2, 2] maximising φ_ṽ − φ_v, the mean NME of
// FP-net's prediction (its map's maximum) when predicted occluded minus when predicted
// visible (ζ_k = 1 where either group would be empty).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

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

struct VisibilityReport {
  int training_maps = 0, test_maps = 0;
  float training_accuracy = 0, test_accuracy = 0;  // with the learned ζ
  float test_accuracy_ml = 0;                      // ζ = 1: the plain ML classifier
  float occluded_fraction = 0;                     // of the test maps: chance is max(p, 1 - p)
};

// Trains on samples with maps and visibility ground truth; the last `test_fraction` of them
// are held out for the report. Throws std::invalid_argument when there are no such samples
// or one class never occurs.
VisibilityModel train_visibility(const std::vector<Sample>& samples, float test_fraction,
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

// FP-net's prediction of each FP: the maximum of its map, in image pixels (2 x 19).
Eigen::Matrix2Xf detected_fps(const ConfidenceMaps& fp_maps);

}  // namespace shr
