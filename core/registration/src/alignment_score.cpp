#include "shr/registration/alignment_score.h"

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
  m.blur = blur_sigma;
  return m;
}

LineView contour_line(const Eigen::Matrix2Xf& nfps) { return nfps.leftCols(17); }
LineView nose_ridge_line(const Eigen::Matrix2Xf& nfps) { return nfps.rightCols(4); }

LineSamples sample_line(const ScoreMaps& maps, const Eigen::Matrix2Xf& image_polyline) {
  const Eigen::Matrix2Xf at = polyline_points(maps.nfp_to_image, image_polyline);
  LineSamples l;
  l.values.resize(at.cols());
  for (Eigen::Index i = 0; i < at.cols(); ++i) l.values[i] = sample_bilinear(maps.nfp_sum, at.col(i));
  l.points = (maps.nfp_to_image.leftCols<2>() * at).colwise() + maps.nfp_to_image.col(2);
  return l;
}

// Computed for every hypothesis: nothing is allocated, and the map transforms' inverses are
// taken once a call.
AlignmentScore alignment_score(const ScoreMaps& maps, const Hypothesis& h,
                               const std::array<bool, kNumFPs>& visible, const ScoreWeights& w) {
  double visible_sum = 0, occluded_sum = 0;
  int visible_count = 0, occluded_count = 0;
  const ImageToMap to_map(maps.fp.map_to_image);
  for (int k = 0; k < kNumFPs; ++k) {
    const float v = sample_bilinear(maps.fp.maps[k], to_map(h.fps.col(k)));
    (visible[k] ? visible_sum : occluded_sum) += v;
    ++(visible[k] ? visible_count : occluded_count);
  }
  double line_sum = 0;
  int lines = 0;
  const auto add = [&](const Eigen::Vector2f& at) {
    line_sum += sample_bilinear(maps.nfp_sum, at);
    ++lines;
  };
  for_each_polyline_point(maps.nfp_to_image, contour_line(h.nfps), 1.0f, add);
  for_each_polyline_point(maps.nfp_to_image, nose_ridge_line(h.nfps), 1.0f, add);
  AlignmentScore s;
  s.s1 = visible_count ? static_cast<float>(visible_sum / visible_count) : 0.0f;
  s.s2 = occluded_count ? static_cast<float>(occluded_sum / occluded_count) : 0.0f;
  s.s3 = lines ? static_cast<float>(line_sum / static_cast<double>(lines)) : 0.0f;
  s.s = w.lambda1 * s.s1 + w.lambda2 * s.s2 + w.lambda3 * s.s3;
  return s;
}

}  // namespace shr
