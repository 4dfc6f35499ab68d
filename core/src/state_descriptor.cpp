#include "shr/state_descriptor.h"

#include <Eigen/LU>
#include <cmath>

#include "shr/detector_model.h"

namespace shr {

namespace {

constexpr float kNfpSpacing = 2.0f;  // map pixels between samples across a sampling line

float bit(float centre, float sample) { return centre > sample ? 0.0f : 1.0f; }

}  // namespace

const std::array<Eigen::Vector2f, kFpDescriptorBits>& fp_pattern() {
  static const std::array<Eigen::Vector2f, kFpDescriptorBits> pattern = [] {
    std::array<Eigen::Vector2f, kFpDescriptorBits> p{};
    const float deg = static_cast<float>(M_PI) / 180.0f;
    for (int i = 0; i < 8; ++i)
      p[i] = 3.0f * Eigen::Vector2f(std::cos(45.0f * i * deg), std::sin(45.0f * i * deg));
    for (int i = 0; i < 12; ++i) {
      const float a = (15.0f + 30.0f * i) * deg;
      p[8 + i] = 6.5f * Eigen::Vector2f(std::cos(a), std::sin(a));
    }
    return p;
  }();
  return pattern;
}

Eigen::VectorXf state_descriptor(const ScoreMaps& maps, const Hypothesis& h,
                                 const std::array<bool, kNumFPs>& visible) {
  Eigen::VectorXf tau = Eigen::VectorXf::Zero(kStateSize);
  int at = 0;
  for (int k = 0; k < kNumFPs; ++k, at += kFpDescriptorBits) {
    if (!visible[k]) continue;
    const cv::Mat& map = maps.fp.maps[k];
    const Eigen::Vector2f c = maps.fp.to_map(h.fps.col(k));
    const float centre = sample_bilinear(map, c);
    for (int i = 0; i < kFpDescriptorBits; ++i)
      tau[at + i] = bit(centre, sample_bilinear(map, c + fp_pattern()[i]));
  }
  // NFP normals from the sampling lines' tangents, in map pixels.
  const Eigen::Matrix2f to_map = maps.nfp_to_image.leftCols<2>().inverse();
  const Eigen::Matrix2Xf nfps = to_map * (h.nfps.colwise() - maps.nfp_to_image.col(2));
  Eigen::Matrix2Xf tangents(2, kNumNFPs);
  tangents.leftCols(17) = polyline_tangents(nfps.leftCols(17));
  tangents.rightCols(4) = polyline_tangents(nfps.rightCols(4));
  for (int k = 0; k < kNumNFPs; ++k, at += kNfpDescriptorBits) {
    const Eigen::Vector2f c = nfps.col(k), n(-tangents(1, k), tangents(0, k));
    const float centre = sample_bilinear(maps.nfp_sum, c);
    for (int i = 0; i < 3; ++i) {
      const float d = kNfpSpacing * (i + 1);
      tau[at + i] = bit(centre, sample_bilinear(maps.nfp_sum, c + d * n));
      tau[at + 3 + i] = bit(centre, sample_bilinear(maps.nfp_sum, c - d * n));
    }
  }
  const Eigen::Vector2f mean = h.fps.rowwise().mean();
  const Eigen::Array2f sd =
      ((h.fps.colwise() - mean).array().square().rowwise().mean()).sqrt().max(1e-6f);
  for (int k = 0; k < kNumFPs; ++k) {
    tau[at++] = (h.fps(0, k) - mean.x()) / sd.x();
    tau[at++] = (h.fps(1, k) - mean.y()) / sd.y();
  }
  return tau;
}

}  // namespace shr
