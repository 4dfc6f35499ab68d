#include "shr/data/face_view.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>
#include <string>

namespace shr {

namespace {

constexpr float kPi = 3.14159265358979f;

float uniform(std::mt19937_64& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

void check_viewable(const Sample& s, int size) {
  if (s.image.empty() || s.image.type() != CV_8UC3)
    throw std::invalid_argument("sample " + s.id + ": a face view needs its RGB image");
  if (!s.truth || s.truth->fps.cols() != kNumFPs || s.truth->nfps.cols() != kNumNFPs)
    throw std::invalid_argument("sample " + s.id + ": a face view needs its ground-truth landmarks");
  if (size < 16) throw std::invalid_argument("a face view must be at least 16 pixels wide");
}

Eigen::Matrix2Xf transformed(const Eigen::Matrix<float, 2, 3>& a, const Eigen::Matrix2Xf& p) {
  return (a.leftCols<2>() * p).colwise() + a.col(2);
}

Eigen::Matrix<float, 2, 3> inverse(const Eigen::Matrix<float, 2, 3>& a) {
  Eigen::Matrix<float, 2, 3> out;
  const Eigen::Matrix2f l = a.leftCols<2>().inverse();
  out << l, -l * a.col(2);
  return out;
}

// The similarity taking image pixels to view pixels: the crop's centre to the view's,
// scaled by `zoom`, rotated by `degrees`, shifted by `shift` view pixels, mirrored if asked.
Eigen::Matrix<float, 2, 3> image_to_view(const cv::Rect2f& crop, int size, float degrees,
                                         float zoom, const Eigen::Vector2f& shift, bool mirror) {
  const float s = zoom * static_cast<float>(size) / crop.width;
  const float c = std::cos(degrees * kPi / 180.0f), n = std::sin(degrees * kPi / 180.0f);
  Eigen::Matrix2f l;
  l << s * c, -s * n, s * n, s * c;
  if (mirror) l.row(0) *= -1.0f;
  const Eigen::Vector2f centre(crop.x + 0.5f * crop.width - 0.5f,
                               crop.y + 0.5f * crop.height - 0.5f);
  const Eigen::Vector2f view_centre = Eigen::Vector2f::Constant(0.5f * (size - 1)) + shift;
  Eigen::Matrix<float, 2, 3> a;
  a << l, view_centre - l * centre;
  return a;
}

template <size_t N>
Eigen::Matrix2Xf permuted(const Eigen::Matrix2Xf& p, const std::array<int, N>& mirror) {
  Eigen::Matrix2Xf out(2, p.cols());
  for (size_t i = 0; i < N; ++i) out.col(mirror[i]) = p.col(static_cast<int>(i));
  return out;
}

FaceView warp(const Sample& s, int size, const Eigen::Matrix<float, 2, 3>& to_view,
              bool mirrored) {
  FaceView v;
  cv::Mat m(2, 3, CV_64F);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) m.at<double>(r, c) = to_view(r, c);
  cv::warpAffine(s.image, v.image, m, cv::Size(size, size), cv::INTER_LINEAR,
                 cv::BORDER_CONSTANT, cv::Scalar::all(0));
  v.fps = transformed(to_view, s.truth->fps);
  v.nfps = transformed(to_view, s.truth->nfps);
  if (mirrored) v.fps = permuted(v.fps, fp_mirror()), v.nfps = permuted(v.nfps, nfp_mirror());
  v.view_to_image = inverse(to_view);
  return v;
}

// Contrast, brightness and saturation jitter of strength `j`.
void jitter_colour(cv::Mat& rgb, float j, std::mt19937_64& rng) {
  if (j <= 0) return;
  const float contrast = uniform(rng, 1 - j, 1 + j), saturation = uniform(rng, 1 - j, 1 + j);
  const float brightness = uniform(rng, -j, j) * 64.0f;
  cv::Mat f;
  rgb.convertTo(f, CV_32FC3);
  cv::Mat grey;
  cv::cvtColor(f, grey, cv::COLOR_RGB2GRAY);
  cv::cvtColor(grey, grey, cv::COLOR_GRAY2RGB);
  f = grey + saturation * (f - grey);
  f = contrast * (f - cv::Scalar::all(128)) + cv::Scalar::all(128 + brightness);
  f.convertTo(rgb, CV_8UC3);  // saturates to [0, 255]
}

}  // namespace

const std::array<int, kNumFPs>& fp_mirror() {
  static const std::array<int, kNumFPs> mirror = [] {
    std::array<int, kNumFPs> m{};
    for (int i = 0; i < kNumFPs; ++i) {
      std::string name(fp_layout()[i].name);
      if (name.rfind("r_", 0) == 0) name[0] = 'l';
      else if (name.rfind("l_", 0) == 0) name[0] = 'r';
      m[i] = i;
      for (int j = 0; j < kNumFPs; ++j)
        if (fp_layout()[j].name == name) m[i] = j;
    }
    return m;
  }();
  return mirror;
}

const std::array<int, kNumNFPs>& nfp_mirror() {
  static const std::array<int, kNumNFPs> mirror = [] {
    std::array<int, kNumNFPs> m{};
    int contour = 0;
    for (const NfpDefinition& d : nfp_layout()) contour += d.kind == NfpKind::Contour;
    for (int i = 0; i < kNumNFPs; ++i)
      m[i] = nfp_layout()[i].kind == NfpKind::Contour ? contour - 1 - i : i;
    return m;
  }();
  return mirror;
}

cv::Rect2f landmark_crop(const Sample& s, float context) {
  return square_crop(landmark_roi(s.truth->fps, s.truth->nfps), context);
}

cv::Rect2f square_crop(const cv::Rect2f& box, float context) {
  const float side = context * std::max(box.width, box.height);
  return {box.x + 0.5f * box.width - 0.5f * side, box.y + 0.5f * box.height - 0.5f * side, side,
          side};
}

FaceView face_view(const Sample& s, int size, float context) {
  check_viewable(s, size);
  return warp(s, size, image_to_view(landmark_crop(s, context), size, 0, 1, {0, 0}, false), false);
}

FaceView augmented_face_view(const Sample& s, int size, float context,
                             const AugmentationSettings& a, uint64_t seed,
                             const cv::Mat& texture_source) {
  check_viewable(s, size);
  std::mt19937_64 rng(seed);
  const float degrees = uniform(rng, -a.rotation, a.rotation);
  const float zoom = std::exp(uniform(rng, -std::log1p(a.scale), std::log1p(a.scale)));
  // y before x: the order of the datasets so far (core/README.md, random draws).
  const float shift_y = uniform(rng, -a.translation, a.translation) * size;
  const float shift_x = uniform(rng, -a.translation, a.translation) * size;
  const Eigen::Vector2f shift(shift_x, shift_y);
  const bool mirror = a.mirror && uniform(rng, 0, 1) < 0.5f;
  FaceView v =
      warp(s, size, image_to_view(landmark_crop(s, context), size, degrees, zoom, shift, mirror),
           mirror);
  jitter_colour(v.image, a.colour, rng);
  if (uniform(rng, 0, 1) < a.occlusion_probability) {
    const float level = uniform(rng, a.occlusion_level_min, a.occlusion_level_max);
    const std::vector<Occluder> patches =
        place_occluders(landmark_roi(v.fps, v.nfps), level, a.occluders, rng);
    const cv::Mat texture = texture_source.empty() ? v.image.clone() : texture_source;
    for (const Occluder& o : patches) draw_occluder(v.image, texture, o, rng);
    v.fp_occluded = under_occluders<kNumFPs>(v.fps, patches);
    v.nfp_occluded = under_occluders<kNumNFPs>(v.nfps, patches);
  }
  return v;
}

}  // namespace shr
