// What every heatmap network of shr_learn is fed (private to shr_learn): RGB images as
// float32 [n, 3, H, W], values in [0, 1] then (v - mean) / std per channel, each image resized
// to `size` when it is not that size already.
#pragma once

#include <torch/script.h>

#include <array>
#include <opencv2/core.hpp>
#include <vector>

namespace shr::detail {

torch::Tensor network_input(const std::vector<cv::Mat>& rgb, const cv::Size& size,
                            const std::array<float, 3>& mean, const std::array<float, 3>& stddev);

}  // namespace shr::detail
