// The synthetic occlusion world: faces of a model at known poses, shapes and expressions,
// rendered on the CPU over a background, occluded by the paper's Fig. 4 patches, with the
// confidence maps a heatmap detector would produce for them (detector_model.h). Everything
// about a sample is known, and the same (config, seed, index) always gives the same sample.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shr/data/sample.h"
#include "shr/model/face_model.h"
#include "shr/synthetic/detector_model.h"

namespace shr {

struct PoseDistribution {
  enum class Kind { Uniform, Normal };
  // Uniform: each angle ~ U(-max, max). Normal: ~ N(0, (max / 2)^2), truncated to +-max.
  Kind kind = Kind::Uniform;
  // The paper draws yaw in +-90; unset, it is the model's yaw limit (yaw_limit.h): a back-less
  // face (the default one) turned further shows its hollow inside, which no photo does.
  std::optional<float> yaw_max;
  float pitch_max = 30.0f, roll_max = 30.0f;  // the paper's range
  std::optional<Eigen::Vector3f> fixed;  // yaw, pitch, roll: every sample at this pose
};

struct SynthConfig {
  cv::Size image{256, 256};
  cv::Size maps{kDefaultMapSize, kDefaultMapSize};
  PoseDistribution pose;
  // The landmarks' box spans this fraction of the image side (300-W crops are 1.6 times the
  // box: 1 / 1.6), times 1 + U(-scale_jitter, scale_jitter); its centre moves by
  // U(-translation_jitter, translation_jitter) of the image side.
  float face_fraction = 1.0f / 1.6f;
  float scale_jitter = 0.1f;
  float translation_jitter = 0.05f;
  // Identity coefficients alpha ~ N(0, I) truncated to +-shape_truncation; the mean shape when
  // the model has no basis (the generic model of the paper's COFW protocol) or when 0.
  float shape_truncation = 3.0f;
  // Expression coefficients ~ N(0, expression_sigma^2) truncated to +-2 sigma; 0: none.
  float expression_sigma = 0.5f;
  // External occlusion: each sample draws its level from this list (fractions of the face
  // ROI, the paper's 1%, 4%, 9%, 16%, 25%; 0 leaves a sample unoccluded), covered by
  // `occluders` patches of equal area. Patch aspect ratios are drawn from
  // [1 / aspect_max, aspect_max] (1: squares, as in Fig. 4).
  std::vector<float> occlusion_levels{0.16f};
  int occluders = 1;
  float occluder_aspect_max = 1.0f;
  DetectorModel detector;
};

// Throws std::invalid_argument naming the setting that is out of range.
void validate(const SynthConfig& config);

// The config with an unset yaw_max set to the model's yaw limit: resolve it once for many
// samples (synthesize resolves it for each sample otherwise, at the cost of measuring it).
SynthConfig for_model(SynthConfig config, const FaceModel& model);

// One sample; `model_ref` is what the sample records as its model ("default" or a path).
Sample synthesize(const FaceModel& model, const std::string& model_ref, const SynthConfig& config,
                  uint64_t seed, int index);

// The settings as JSON text, for a sample's provenance.
std::string config_json(const SynthConfig& config);

}  // namespace shr
