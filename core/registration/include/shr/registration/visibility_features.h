// The two features of the paper's visibility inference (Section 3.2), computed on one FP
// confidence map: a visible landmark's map has high contrast and a small, concrete
// foreground; an occluded one's a low contrast, a large response region and a long tail.
#pragma once

#include <opencv2/core.hpp>

namespace shr {

inline constexpr float kEpsilon1 = 0.1f;  // the paper's ε1

struct VisibilityFeatures {
  float f1 = 0;  // the fraction of pixels above ε1 · θa (θa: the map's highest value)
  float f2 = 0;  // u1 / u2: the mass above t2 over the whole map's mass
};

// Throws std::invalid_argument for an empty or non-float map. A map with no mass (all zeros)
// gives f1 = 0 and f2 = 0.
VisibilityFeatures visibility_features(const cv::Mat& map, float t2, float epsilon1 = kEpsilon1);

}  // namespace shr
