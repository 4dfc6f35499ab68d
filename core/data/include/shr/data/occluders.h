// The paper's Fig. 4 occluders: rectangular patches of equal area covering a fraction of the
// face ROI, textured with a solid colour, coloured noise, or a crop of the face image itself
// (the hardest: it looks like face). The synthetic world draws them over its renders; real
// photos get them to be evaluated (and, later, trained) under occlusion.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "shr/data/sample.h"

namespace shr {

struct OccluderSettings {
  int count = 1;            // patches sharing the level's area
  float aspect_max = 1.0f;  // aspect ratios drawn from [1 / aspect_max, aspect_max]
};

// Patches of equal area, `level` times the ROI's area in all, each inside the ROI.
std::vector<Occluder> place_occluders(const cv::Rect2f& roi, float level,
                                      const OccluderSettings& settings, std::mt19937_64& rng);

// Paints a patch into `image`; "crop" textures come from `texture_source` (the clean image).
void draw_occluder(cv::Mat& image, const cv::Mat& texture_source, const Occluder& o,
                   std::mt19937_64& rng);

// Which of `points` (2 x N) lie under any of the occluders.
template <int N>
std::array<bool, N> under_occluders(const Eigen::Matrix2Xf& points,
                                    const std::vector<Occluder>& occluders) {
  std::array<bool, N> out{};
  for (int i = 0; i < N; ++i) {
    for (const Occluder& o : occluders) {
      const cv::Rect2f& r = o.rect;
      out[i] = out[i] || (points(0, i) >= r.x && points(0, i) <= r.x + r.width &&
                          points(1, i) >= r.y && points(1, i) <= r.y + r.height);
    }
  }
  return out;
}

// Occludes a sample with ground-truth landmarks (a 300-W photo, say): patches over its ROI
// drawn into its image, recorded in its truth, and the FPs and NFPs under them marked
// externally occluded (self-occlusion stays as it was). Its maps no longer describe the image
// and are dropped. The same seed gives the same patches. Throws std::invalid_argument for a
// sample without ground truth or a level outside [0, 1].
void occlude_sample(Sample& sample, float level, const OccluderSettings& settings, uint64_t seed);

}  // namespace shr
