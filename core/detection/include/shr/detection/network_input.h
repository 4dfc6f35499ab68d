// What every heatmap network is fed, in inference and in training: RGB images as float32
// [n, 3, H, W], values in [0, 1] then (v - mean) / std per channel, each image resized to
// `size` (INTER_AREA) when it is not that size already.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "shr/detection/torch_runtime.h"

namespace shr {

FloatTensor network_input(const std::vector<cv::Mat>& rgb, const cv::Size& size,
                          const std::array<float, 3>& mean, const std::array<float, 3>& stddev);

}  // namespace shr
