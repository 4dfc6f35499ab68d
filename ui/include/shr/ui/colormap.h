// The colormap for confidence maps (perceptually ordered, dark to bright, like "inferno"),
// used for the overlay and for its legend alike.
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>

namespace shr::ui {

// RGB of t in [0, 1] (clamped).
std::array<uint8_t, 3> colormap(float t);

// An RGBA overlay of a CV_32F map: colour by (v - lo) / (hi - lo), and alpha growing with it
// so that low confidence leaves the image visible.
cv::Mat colorize(const cv::Mat& map, float lo, float hi);

}  // namespace shr::ui
