// The alignment score of eq. (1): s = λ1 s1 + λ2 s2 + λ3 s3, sampled on blurred maps.
//   s1: the mean of H_a (each FP on its own map) at the projected visible FPs,
//   s2: the same at the projected occluded FPs,
//   s3: the mean of H_b^Σ along the sampling lines Θ1 (the 17 contour NFPs, in order) and
//       Θ2 (the 4 nose-ridge NFPs) through the projected NFPs, sampled every map pixel.
#pragma once

#include <array>

#include "shr/data/confidence_maps.h"
#include "shr/data/sample.h"
#include "shr/registration/hypothesis.h"

namespace shr {

struct ScoreWeights {
  float lambda1 = 0.21f, lambda2 = 0.60f, lambda3 = 0.19f;  // the paper's final values
};

// The paper blurs the maps "to increase the tolerance to slight alignment error" without a
// width; 1.5 map pixels (4.8 image pixels on 256-pixel crops) keeps a visible peak's
// response above half its height within about the detector's localisation error.
inline constexpr float kDefaultScoreBlur = 1.5f;

// What the score and the state sample: blurred H_a and blurred H_b^Σ.
struct ScoreMaps {
  ConfidenceMaps fp;  // blurred H_a
  cv::Mat nfp_sum;    // blurred H_b^Σ
  Eigen::Matrix<float, 2, 3> nfp_to_image = Eigen::Matrix<float, 2, 3>::Identity();
  float blur = 0;  // the Gaussian's sigma, map pixels

  // Throws std::invalid_argument when the sample lacks either set of maps.
  static ScoreMaps from(const Sample& sample, float blur_sigma = kDefaultScoreBlur);
};

struct AlignmentScore {
  float s1 = 0, s2 = 0, s3 = 0, s = 0;
};

// The sampling lines Θ1 and Θ2 of a hypothesis's NFPs, as views of `nfps`.
using LineView = Eigen::Block<const Eigen::Matrix2Xf, 2, Eigen::Dynamic, true>;
LineView contour_line(const Eigen::Matrix2Xf& nfps);     // Θ1: NFPs 0-16
LineView nose_ridge_line(const Eigen::Matrix2Xf& nfps);  // Θ2: NFPs 17-20

// What s3 samples along one sampling line: the points (image pixels) and blurred H_b^Σ there.
struct LineSamples {
  Eigen::Matrix2Xf points;
  Eigen::VectorXf values;
};
LineSamples sample_line(const ScoreMaps& maps, const Eigen::Matrix2Xf& image_polyline);

AlignmentScore alignment_score(const ScoreMaps& maps, const Hypothesis& h,
                               const std::array<bool, kNumFPs>& visible,
                               const ScoreWeights& weights = {});

}  // namespace shr
