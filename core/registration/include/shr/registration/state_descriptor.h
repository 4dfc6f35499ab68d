// The state τ of a hypothesis (Section 3.4): how its projected landmarks sit on the maps.
//   - per FP, 20 bits on a 14x14 map-pixel neighbourhood of blurred H_a (its own map): bit i
//     is 0 when the centre's value exceeds sample i's, else 1 — all zeros on a peak, and all
//     zeros for an occluded FP (its map is not to be trusted);
//   - per NFP, 6 bits on blurred H_b^Σ, three samples on each side of the NFP along the
//     normal of its sampling line (Θ1 or Θ2), 2, 4 and 6 map pixels out, same comparison;
//   - the z-scores of the projected FPs' x and y (pose and non-rigid shape).
// U·20 + V·6 + U·2 = 544 values, in that order; z-scores interleaved (x0, y0, x1, ...).
//
// The FP pattern (Fig. 3b leaves it open): 8 samples on a ring of radius 3 map pixels at
// 0°, 45°, ..., then 12 on a ring of radius 6.5 at 15°, 45°, ..., all inside the 14x14
// neighbourhood; the inner ring senses small offsets, the outer ring the side of the peak
// a far-off FP lies on. The paper lets the NFP spacing vary by a pixel with the line's
// local gradient; we keep it at 2 map pixels exactly.
#pragma once

#include <Eigen/Core>
#include <array>

#include "shr/registration/alignment_score.h"
#include "shr/registration/hypothesis.h"

namespace shr {

inline constexpr int kFpDescriptorBits = 20;
inline constexpr int kNfpDescriptorBits = 6;
inline constexpr float kFpPatternSide = 14.0f;  // map pixels: the pattern's neighbourhood
inline constexpr int kStateSize =
    kNumFPs * kFpDescriptorBits + kNumNFPs * kNfpDescriptorBits + kNumFPs * 2;
static_assert(kStateSize == 544, "the paper's state has 544 values");

// The 20 offsets of the FP pattern, in map pixels.
const std::array<Eigen::Vector2f, kFpDescriptorBits>& fp_pattern();

// What one landmark's bits compare, for inspection: its centre and samples (image pixels),
// the blurred map's values there, and the bits they give.
struct DescriptorSamples {
  Eigen::Vector2f centre = Eigen::Vector2f::Zero();
  float centre_value = 0;
  Eigen::Matrix2Xf points;  // 20 for an FP (fp_pattern order), 6 for an NFP (+2, +4, +6, -2, ...)
  Eigen::VectorXf values, bits;
  bool used = true;  // false: an occluded FP, whose bits are zeros whatever its map says
};

struct StateSamples {
  std::array<DescriptorSamples, kNumFPs> fps;
  std::array<DescriptorSamples, kNumNFPs> nfps;
};

StateSamples state_samples(const ScoreMaps& maps, const Hypothesis& h,
                           const std::array<bool, kNumFPs>& visible);

// τ: the bits of state_samples, then the z-scores.
Eigen::VectorXf state_descriptor(const ScoreMaps& maps, const Hypothesis& h,
                                 const std::array<bool, kNumFPs>& visible);
// The same into `tau` (sized once, then reused: nothing is allocated).
void state_descriptor(const ScoreMaps& maps, const Hypothesis& h,
                      const std::array<bool, kNumFPs>& visible, Eigen::VectorXf& tau);

}  // namespace shr
