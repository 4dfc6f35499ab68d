// The networks' input (shr/detection/network_input.h) as a libtorch tensor, for training.
#pragma once

#include <torch/script.h>

#include "shr/detection/network_input.h"

namespace shr::detail {

inline torch::Tensor network_input(const std::vector<cv::Mat>& rgb, const cv::Size& size,
                                   const std::array<float, 3>& mean, const std::array<float, 3>& stddev) {
  FloatTensor x = shr::network_input(rgb, size, mean, stddev);
  return torch::from_blob(x.values.data(), x.shape, torch::kFloat32).clone();
}

}  // namespace shr::detail
