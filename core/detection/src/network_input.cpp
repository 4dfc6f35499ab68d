#include "shr/detection/network_input.h"

#include <opencv2/imgproc.hpp>

namespace shr {

FloatTensor network_input(const std::vector<cv::Mat>& rgb, const cv::Size& size,
                          const std::array<float, 3>& mean, const std::array<float, 3>& stddev) {
  const int64_t n = static_cast<int64_t>(rgb.size()), plane = static_cast<int64_t>(size.area());
  FloatTensor x{{n, 3, size.height, size.width}, std::vector<float>(static_cast<size_t>(n * 3 * plane))};
  for (size_t i = 0; i < rgb.size(); ++i) {
    cv::Mat resized = rgb[i], input;
    if (rgb[i].size() != size) cv::resize(rgb[i], resized, size, 0, 0, cv::INTER_AREA);
    resized.convertTo(input, CV_32FC3, 1.0 / 255.0);
    float* out = x.values.data() + static_cast<int64_t>(i) * 3 * plane;
    for (int c = 0; c < 3; ++c) {
      // Times the reciprocal, as libtorch divides by a scalar: the values stay those that the
      // shipped networks were trained and validated on.
      const float scale = 1.0f / stddev[c];
      for (int y = 0; y < size.height; ++y) {
        const float* row = input.ptr<float>(y);
        float* to = out + c * plane + static_cast<int64_t>(y) * size.width;
        for (int px = 0; px < size.width; ++px) to[px] = (row[3 * px + c] - mean[c]) * scale;
      }
    }
  }
  return x;
}

}  // namespace shr
