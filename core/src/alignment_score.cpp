#include "shr/alignment_score.h"

#include <stdexcept>

namespace shr {

ScoreMaps ScoreMaps::from(const Sample& sample, float blur_sigma) {
  if (!sample.fp_maps || !sample.nfp_maps) {
    throw std::invalid_argument("sample " + sample.id +
                                ": the alignment score needs both H_a and H_b");
  }
  sample.fp_maps->validate("sample " + sample.id + " H_a", kNumFPs);
  sample.nfp_maps->validate("sample " + sample.id + " H_b", kNumNFPs);
  ScoreMaps m;
  m.fp = sample.fp_maps->blurred(blur_sigma);
  ConfidenceMaps sum;
  sum.maps = {sample.nfp_maps->sum()};
  sum.map_to_image = sample.nfp_maps->map_to_image;
  m.nfp_sum = sum.blurred(blur_sigma).maps.front();
  m.nfp_to_image = sample.nfp_maps->map_to_image;
  return m;
}

Eigen::Matrix2Xf contour_line(const Eigen::Matrix2Xf& nfps) { return nfps.leftCols(17); }
Eigen::Matrix2Xf nose_ridge_line(const Eigen::Matrix2Xf& nfps) { return nfps.rightCols(4); }

AlignmentScore alignment_score(const ScoreMaps& maps, const Hypothesis& h,
                               const std::array<bool, kNumFPs>& visible, const ScoreWeights& w) {
  double visible_sum = 0, occluded_sum = 0;
  int visible_count = 0, occluded_count = 0;
  for (int k = 0; k < kNumFPs; ++k) {
    const float v = sample_bilinear(maps.fp.maps[k], maps.fp.to_map(h.fps.col(k)));
    (visible[k] ? visible_sum : occluded_sum) += v;
    ++(visible[k] ? visible_count : occluded_count);
  }
  const PolylineSamples a = sample_polyline(maps.nfp_sum, maps.nfp_to_image, contour_line(h.nfps));
  const PolylineSamples b =
      sample_polyline(maps.nfp_sum, maps.nfp_to_image, nose_ridge_line(h.nfps));
  AlignmentScore s;
  s.s1 = visible_count ? static_cast<float>(visible_sum / visible_count) : 0.0f;
  s.s2 = occluded_count ? static_cast<float>(occluded_sum / occluded_count) : 0.0f;
  s.s3 = a.count + b.count ? static_cast<float>((a.sum + b.sum) / (a.count + b.count)) : 0.0f;
  s.s = w.lambda1 * s.s1 + w.lambda2 * s.s2 + w.lambda3 * s.s3;
  return s;
}

}  // namespace shr
