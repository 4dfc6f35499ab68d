#include "shr/data/occluders.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace shr {

namespace {

float uniform(std::mt19937_64& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

// Channels last to first: the order of the datasets so far (core/README.md, random draws).
cv::Vec3b random_colour(std::mt19937_64& rng) {
  cv::Vec3b c;
  for (int k = 2; k >= 0; --k) c[k] = static_cast<uchar>(uniform(rng, 0, 255));
  return c;
}

}  // namespace

std::vector<Occluder> place_occluders(const cv::Rect2f& roi, float level,
                                      const OccluderSettings& c, std::mt19937_64& rng) {
  std::vector<Occluder> out;
  if (level <= 0 || c.count <= 0) return out;
  static const char* const kTextures[] = {"solid", "noise", "crop"};
  const float area = level * roi.area() / static_cast<float>(c.count);
  for (int i = 0; i < c.count; ++i) {
    const float aspect = std::exp(
        uniform(rng, -std::log(c.aspect_max), std::log(c.aspect_max) + 1e-9f));
    float w = std::sqrt(area * aspect), h = std::sqrt(area / aspect);
    if (w > roi.width) w = roi.width, h = area / w;  // keep the area: the ROI bounds one side
    if (h > roi.height) h = roi.height, w = std::min(roi.width, area / h);
    // y before x: the order of the datasets so far (core/README.md, random draws).
    const float y = roi.y + uniform(rng, 0, roi.height - h);
    const float x = roi.x + uniform(rng, 0, roi.width - w);
    const cv::Rect2f rect(x, y, w, h);
    out.push_back({rect, kTextures[std::uniform_int_distribution<int>(0, 2)(rng)]});
  }
  return out;
}

void draw_occluder(cv::Mat& image, const cv::Mat& clean, const Occluder& o, std::mt19937_64& rng) {
  const cv::Rect r = cv::Rect(cv::Point(static_cast<int>(std::round(o.rect.x)),
                                        static_cast<int>(std::round(o.rect.y))),
                              cv::Point(static_cast<int>(std::round(o.rect.br().x)),
                                        static_cast<int>(std::round(o.rect.br().y)))) &
                     cv::Rect(0, 0, image.cols, image.rows);
  if (r.empty()) return;
  cv::Mat patch(r.size(), CV_8UC3);
  if (o.texture == "solid") {
    patch.setTo(random_colour(rng));
  } else if (o.texture == "noise") {
    cv::Mat coarse(std::max(2, r.height / 6), std::max(2, r.width / 6), CV_8UC3);
    for (int y = 0; y < coarse.rows; ++y)
      for (int x = 0; x < coarse.cols; ++x)
        coarse.at<cv::Vec3b>(y, x) = random_colour(rng);
    cv::resize(coarse, patch, r.size(), 0, 0, cv::INTER_NEAREST);
  } else {
    const int x =
        static_cast<int>(uniform(rng, 0, static_cast<float>(std::max(0, clean.cols - r.width))));
    const int y =
        static_cast<int>(uniform(rng, 0, static_cast<float>(std::max(0, clean.rows - r.height))));
    clean(cv::Rect(x, y, r.width, r.height) & cv::Rect(0, 0, clean.cols, clean.rows)).copyTo(patch);
    if (patch.size() != r.size()) cv::resize(patch, patch, r.size());
  }
  patch.copyTo(image(r));
}

void occlude_sample(Sample& s, float level, const OccluderSettings& settings, uint64_t seed) {
  if (!s.truth) throw std::invalid_argument("sample " + s.id + ": occluding it needs its ground-truth landmarks");
  if (!(level >= 0 && level <= 1)) throw std::invalid_argument("the occlusion level must be in [0, 1]");
  std::mt19937_64 rng(seed);
  GroundTruth& truth = *s.truth;
  const std::vector<Occluder> patches = place_occluders(s.roi, level, settings, rng);
  const cv::Mat clean = s.image.clone();
  for (const Occluder& o : patches) draw_occluder(s.image, clean, o, rng);
  truth.occluders.insert(truth.occluders.end(), patches.begin(), patches.end());
  if (!truth.fp_visibility) truth.fp_visibility = Visibility<kNumFPs>{};
  if (!truth.nfp_visibility) truth.nfp_visibility = Visibility<kNumNFPs>{};
  const auto fp_under = under_occluders<kNumFPs>(truth.fps, truth.occluders);
  const auto nfp_under = under_occluders<kNumNFPs>(truth.nfps, truth.occluders);
  for (int k = 0; k < kNumFPs; ++k) truth.fp_visibility->externally_occluded[k] = fp_under[k];
  for (int k = 0; k < kNumNFPs; ++k) truth.nfp_visibility->externally_occluded[k] = nfp_under[k];
  s.fp_maps.reset();
  s.nfp_maps.reset();
}

}  // namespace shr
