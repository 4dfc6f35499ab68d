// The landmark layouts of the paper (Fig. 3a): 19 fiducial points (FPs, H_a) and 21
// non-fiducial points (NFPs, H_b), defined by their 300-W (iBUG 68) correspondences.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string_view>
#include <vector>

namespace shr {

inline constexpr int kNumFPs = 19;   // U
inline constexpr int kNumNFPs = 21;  // V
inline constexpr int kNumIbug = 68;

// Where an NFP lies: on the facial contour (sampling line Θ1) or the nose ridge (Θ2).
enum class NfpKind { Contour, NoseRidge };

struct FpDefinition {
  std::string_view name;
  // 1-based 300-W indices; the FP is their mean (eye and mouth centres average several).
  std::vector<int> ibug;
};

struct NfpDefinition {
  std::string_view name;
  int ibug;  // 1-based 300-W index
  NfpKind kind;
};

// FP-19 in the order of DESIGN.md (image-left to image-right for a frontal face). Names
// say the subject's side, as 300-W does: "r_" is the subject's right, the image left.
const std::array<FpDefinition, kNumFPs>& fp_layout();
// NFP-21: jaw contour 1-17, then nose ridge 28-31.
const std::array<NfpDefinition, kNumNFPs>& nfp_layout();

// The 19 FPs (2 x 19) and 21 NFPs (2 x 21) of 68 iBUG points (2 x 68, 300-W order).
Eigen::Matrix2Xf fps_from_ibug68(const Eigen::Matrix2Xf& ibug);
Eigen::Matrix2Xf nfps_from_ibug68(const Eigen::Matrix2Xf& ibug);

// FP index of the chin and nose tip, which are also NFPs (evaluations count them once).
inline constexpr int kChinFp = 18;
inline constexpr int kNoseTipFp = 13;

}  // namespace shr
