// Where a confidence map peaks, in map pixels: the point a map becomes (FP-net's x_a,
// NFP-net's x_b, the viewer's detections, the SPs' initialisation).
//
// The paper takes each map's maximum. An 80x80 cell is about 2 % of the face, and the
// integer argmax alone costs ~0.38 cell on average, so the default refines it to a sub-pixel
// point by DARK (Zhang et al., "Distribution-Aware Coordinate Representation for Human Pose
// Estimation", CVPR 2020): the map is modulated by a Gaussian of the training targets' σ,
// which makes its logarithm close to a quadratic around the peak, and one Newton step of the
// log map's second-order Taylor expansion at the argmax gives the peak. The argmax stays an
// option (the ablation's, and the paper's).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>

#include "shr/data/confidence_maps.h"

namespace shr {

enum class PeakMethod { argmax, dark };

struct PeakDecoding {
  PeakMethod method = PeakMethod::dark;
  float sigma = 1.5f;  // the training targets' Gaussian width, map pixels (shr train-detector's)
};

inline constexpr float kMaxPeakSigma = 10.0f;  // map pixels: an eighth of the paper's 80-pixel map

// The peak of a CV_32F map, in map pixels (origin at the top-left pixel's centre). DARK's
// step never leaves the argmax's cell (at most half a pixel along each axis, so two peaks
// never average); a flat map, a ridge, a saddle or a non-finite neighbourhood keep the
// argmax; beyond the border the modulation repeats the border's pixels.
Eigen::Vector2f map_peak(const cv::Mat& map, const PeakDecoding& decoding = {});

// Each map's peak, in image pixels (2 x count).
Eigen::Matrix2Xf map_peaks(const ConfidenceMaps& maps, const PeakDecoding& decoding = {});

// "argmax" / "dark", and back (std::invalid_argument naming the accepted names).
const char* peak_method_name(PeakMethod method);
PeakMethod peak_method_from_name(const std::string& name);

}  // namespace shr
