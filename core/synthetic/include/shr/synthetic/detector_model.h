// A model of what a heatmap network (FP-net, NFP-net) outputs for a face whose landmarks we
// know, after the paper's Fig. 2: a visible landmark gets a sharp, high-contrast peak near
// the truth; an occluded one a weak, broad, long-tailed response whose mode may be displaced
// (the network "is forced to make a prediction"); NFP maps follow the visible silhouette and
// fade where it is hidden; every map has some background clutter.
//
// Every length is in map pixels (80x80 maps by default); amplitudes are confidences in
// [0, 1]. All randomness comes from the generator passed in.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "shr/data/confidence_maps.h"

namespace shr {

struct DetectorModel {
  // A visible FP: amplitude ~ U(a - j, a + j), a Gaussian of this width, at the truth plus
  // N(0, localisation_noise^2) in each axis.
  float visible_amplitude = 0.85f;
  float visible_amplitude_jitter = 0.12f;
  float visible_sigma = 1.3f;
  float localisation_noise = 0.5f;
  // A visible FP the network is unsure of anyway (blur, low contrast): this probability,
  // amplitude and width scaled by these factors.
  float weak_visible_probability = 0.08f;
  float weak_visible_amplitude = 0.45f;
  float weak_visible_sigma = 1.8f;

  // An occluded FP (self- or externally): amplitude ~ U(a - j, a + j); the mode displaced by
  // N(0, occluded_displacement^2); a broad Gaussian core mixed with a Cauchy tail
  // (weight occluded_tail, half-width occluded_tail_gamma): the long tail of Fig. 2(R).
  float occluded_amplitude = 0.32f;
  float occluded_amplitude_jitter = 0.14f;
  float occluded_sigma = 3.5f;
  float occluded_displacement = 3.0f;
  float occluded_tail = 0.35f;
  float occluded_tail_gamma = 7.0f;
  // The network still finds some occluded FPs (eyes behind sunglasses, the paper's
  // "detector-specific visibility"): this probability gives a visible-like peak at this
  // fraction of the visible amplitude.
  float see_through_probability = 0.12f;
  float see_through_amplitude = 0.7f;

  // An NFP: an anisotropic peak elongated along the contour (the network knows the
  // silhouette better than where on it the point is). A hidden NFP fades and spreads.
  float nfp_amplitude = 0.75f;
  float nfp_amplitude_jitter = 0.1f;
  float nfp_sigma_along = 2.4f;
  float nfp_sigma_across = 1.0f;
  float nfp_localisation_noise = 0.6f;
  float nfp_hidden_fade = 0.3f;
  float nfp_hidden_spread = 2.2f;
  float nfp_hidden_displacement = 2.0f;

  // Clutter on every map: a few faint blobs at random places, and per-pixel noise |N(0, s)|.
  int clutter_blobs = 3;
  float clutter_amplitude = 0.12f;
  float clutter_sigma = 2.5f;
  float pixel_noise = 0.01f;
};

// The parameters by name, as JSON text ({"visible_sigma": 1.3, ...}).
std::string detector_json(const DetectorModel& model);

// Sets the parameters a JSON object names (any subset); throws std::runtime_error naming
// `where` and the key when a key is unknown or a value is not a non-negative number.
void apply_detector_json(DetectorModel& model, const std::string& json_text,
                         const std::string& where);

// What the detector looks at: landmarks in image pixels, whether each is hidden, and for
// NFPs the direction of the contour through it.
struct DetectorInput {
  Eigen::Matrix2Xf points;
  std::vector<bool> hidden;
  Eigen::Matrix2Xf tangents;  // unit vectors, image space; NFPs only
};

// H_a: one map per FP, of `size`, covering the image by `map_to_image`.
ConfidenceMaps simulate_fp_maps(const DetectorModel& model, const DetectorInput& input,
                                const cv::Size& size,
                                const Eigen::Matrix<float, 2, 3>& map_to_image,
                                std::mt19937_64& rng);

// H_b: one map per NFP, elongated along the tangents.
ConfidenceMaps simulate_nfp_maps(const DetectorModel& model, const DetectorInput& input,
                                 const cv::Size& size,
                                 const Eigen::Matrix<float, 2, 3>& map_to_image,
                                 std::mt19937_64& rng);

}  // namespace shr
