#include "shr/registration/state_descriptor.h"

#include <Eigen/LU>
#include <cmath>

#include "shr/model/contour.h"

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

namespace {

// Walks every sample τ compares, in τ's order, calling
//   fp(k, centre, centre_value, i, at, value) for FP k's sample i and
//   nfp(k, centre, centre_value, i, at, value) for NFP k's,
// with points in map pixels. Shared by τ (which must stay allocation-light: it is computed
// at every move) and the inspection view of it.
template <typename FpVisitor, typename NfpVisitor>
void visit_samples(const ScoreMaps& maps, const Hypothesis& h, FpVisitor&& fp, NfpVisitor&& nfp) {
  const std::array<Eigen::Vector2f, kFpDescriptorBits>& pattern = fp_pattern();
  const ImageToMap fp_to_map(maps.fp.map_to_image);
  for (int k = 0; k < kNumFPs; ++k) {
    const cv::Mat& map = maps.fp.maps[k];
    const Eigen::Vector2f c = fp_to_map(h.fps.col(k));
    const float centre = sample_bilinear(map, c);
    for (int i = 0; i < kFpDescriptorBits; ++i) {
      const Eigen::Vector2f at = c + pattern[i];
      fp(k, c, centre, i, at, sample_bilinear(map, at));
    }
  }
  // NFP normals from the sampling lines' tangents, in map pixels (fixed-size: no allocation).
  const ImageToMap to_map(maps.nfp_to_image);
  Eigen::Matrix<float, 2, kNumNFPs> nfps, tangents;
  for (int k = 0; k < kNumNFPs; ++k) nfps.col(k) = to_map(h.nfps.col(k));
  nfp_tangents(nfps, tangents);
  for (int k = 0; k < kNumNFPs; ++k) {
    const Eigen::Vector2f c = nfps.col(k), n(-tangents(1, k), tangents(0, k));
    const float centre = sample_bilinear(maps.nfp_sum, c);
    for (int i = 0; i < kNfpDescriptorBits; ++i) {
      const float side = i < 3 ? 1.0f : -1.0f;  // +2, +4, +6 along the normal, then -2, ...
      const Eigen::Vector2f at = c + side * kNfpSpacing * static_cast<float>(i % 3 + 1) * n;
      nfp(k, c, centre, i, at, sample_bilinear(maps.nfp_sum, at));
    }
  }
}

Eigen::Vector2f apply(const Eigen::Matrix<float, 2, 3>& a, const Eigen::Vector2f& p) {
  return a.leftCols<2>() * p + a.col(2);
}

// Sizes `d` for `bits` samples around a centre (map pixels) and fills the centre.
void begin(DescriptorSamples& d, int bits, const Eigen::Matrix<float, 2, 3>& to_image,
           const Eigen::Vector2f& centre, float value) {
  d.centre = apply(to_image, centre);
  d.centre_value = value;
  d.points.resize(2, bits);
  d.values.resize(bits);
  d.bits = Eigen::VectorXf::Zero(bits);
}

}  // namespace

StateSamples state_samples(const ScoreMaps& maps, const Hypothesis& h,
                           const std::array<bool, kNumFPs>& visible) {
  StateSamples out;
  const auto record = [](DescriptorSamples& d, int bits, const Eigen::Matrix<float, 2, 3>& to_image,
                         const Eigen::Vector2f& c, float centre, int i, const Eigen::Vector2f& at,
                         float value) {
    if (i == 0) begin(d, bits, to_image, c, centre);
    d.points.col(i) = apply(to_image, at);
    d.values[i] = value;
    if (d.used) d.bits[i] = bit(centre, value);
  };
  for (int k = 0; k < kNumFPs; ++k) out.fps[k].used = visible[k];
  visit_samples(
      maps, h,
      [&](int k, const Eigen::Vector2f& c, float centre, int i, const Eigen::Vector2f& at, float v) {
        record(out.fps[k], kFpDescriptorBits, maps.fp.map_to_image, c, centre, i, at, v);
      },
      [&](int k, const Eigen::Vector2f& c, float centre, int i, const Eigen::Vector2f& at, float v) {
        record(out.nfps[k], kNfpDescriptorBits, maps.nfp_to_image, c, centre, i, at, v);
      });
  return out;
}

void state_descriptor(const ScoreMaps& maps, const Hypothesis& h,
                      const std::array<bool, kNumFPs>& visible, Eigen::VectorXf& tau) {
  tau.setZero(kStateSize);
  visit_samples(
      maps, h,
      [&](int k, const Eigen::Vector2f&, float centre, int i, const Eigen::Vector2f&, float v) {
        if (visible[k]) tau[k * kFpDescriptorBits + i] = bit(centre, v);
      },
      [&](int k, const Eigen::Vector2f&, float centre, int i, const Eigen::Vector2f&, float v) {
        tau[kNumFPs * kFpDescriptorBits + k * kNfpDescriptorBits + i] = bit(centre, v);
      });
  int at = kNumFPs * kFpDescriptorBits + kNumNFPs * kNfpDescriptorBits;
  const Eigen::Vector2f mean = h.fps.rowwise().mean();
  const Eigen::Array2f sd =
      ((h.fps.colwise() - mean).array().square().rowwise().mean()).sqrt().max(1e-6f);
  for (int k = 0; k < kNumFPs; ++k) {
    tau[at++] = (h.fps(0, k) - mean.x()) / sd.x();
    tau[at++] = (h.fps(1, k) - mean.y()) / sd.y();
  }
}

Eigen::VectorXf state_descriptor(const ScoreMaps& maps, const Hypothesis& h,
                                 const std::array<bool, kNumFPs>& visible) {
  Eigen::VectorXf tau;
  state_descriptor(maps, h, visible, tau);
  return tau;
}

}  // namespace shr
