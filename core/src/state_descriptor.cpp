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

StateSamples state_samples(const ScoreMaps& maps, const Hypothesis& h,
                           const std::array<bool, kNumFPs>& visible) {
  StateSamples out;
  const auto& fp_to_image = maps.fp.map_to_image;
  for (int k = 0; k < kNumFPs; ++k) {
    DescriptorSamples& d = out.fps[k];
    const cv::Mat& map = maps.fp.maps[k];
    const Eigen::Vector2f c = maps.fp.to_map(h.fps.col(k));
    d.centre = h.fps.col(k);
    d.centre_value = sample_bilinear(map, c);
    d.used = visible[k];
    d.points.resize(2, kFpDescriptorBits);
    d.values.resize(kFpDescriptorBits);
    d.bits = Eigen::VectorXf::Zero(kFpDescriptorBits);
    for (int i = 0; i < kFpDescriptorBits; ++i) {
      const Eigen::Vector2f at = c + fp_pattern()[i];
      d.points.col(i) = fp_to_image.leftCols<2>() * at + fp_to_image.col(2);
      d.values[i] = sample_bilinear(map, at);
      if (d.used) d.bits[i] = bit(d.centre_value, d.values[i]);
    }
  }
  // NFP normals from the sampling lines' tangents, in map pixels.
  const Eigen::Matrix2f to_map = maps.nfp_to_image.leftCols<2>().inverse();
  const Eigen::Matrix2Xf nfps = to_map * (h.nfps.colwise() - maps.nfp_to_image.col(2));
  Eigen::Matrix2Xf tangents(2, kNumNFPs);
  tangents.leftCols(17) = polyline_tangents(nfps.leftCols(17));
  tangents.rightCols(4) = polyline_tangents(nfps.rightCols(4));
  for (int k = 0; k < kNumNFPs; ++k) {
    DescriptorSamples& d = out.nfps[k];
    const Eigen::Vector2f c = nfps.col(k), n(-tangents(1, k), tangents(0, k));
    d.centre = h.nfps.col(k);
    d.centre_value = sample_bilinear(maps.nfp_sum, c);
    d.points.resize(2, kNfpDescriptorBits);
    d.values.resize(kNfpDescriptorBits);
    d.bits.resize(kNfpDescriptorBits);
    for (int i = 0; i < kNfpDescriptorBits; ++i) {
      const float side = i < 3 ? 1.0f : -1.0f;
      const Eigen::Vector2f at = c + side * kNfpSpacing * static_cast<float>(i % 3 + 1) * n;
      d.points.col(i) = maps.nfp_to_image.leftCols<2>() * at + maps.nfp_to_image.col(2);
      d.values[i] = sample_bilinear(maps.nfp_sum, at);
      d.bits[i] = bit(d.centre_value, d.values[i]);
    }
  }
  return out;
}

Eigen::VectorXf state_descriptor(const ScoreMaps& maps, const Hypothesis& h,
                                 const std::array<bool, kNumFPs>& visible) {
  const StateSamples samples = state_samples(maps, h, visible);
  Eigen::VectorXf tau(kStateSize);
  int at = 0;
  for (const DescriptorSamples& d : samples.fps) {
    tau.segment(at, kFpDescriptorBits) = d.bits;
    at += kFpDescriptorBits;
  }
  for (const DescriptorSamples& d : samples.nfps) {
    tau.segment(at, kNfpDescriptorBits) = d.bits;
    at += kNfpDescriptorBits;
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
