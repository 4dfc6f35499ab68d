// The view of a face a heatmap network (FP-net, NFP-net) is trained and evaluated on: the
// square crop around the ground-truth landmarks, `context` times their box's larger side
// (1.6 by default, the crop of the 300-W data in ../shared), warped to the network's input
// size, with its landmarks in view pixels. Training views add the augmentation the networks
// need to face real photos: rotation, scale, translation, mirroring (left and right
// landmarks swapped), colour, and the paper's Fig. 4 occluders textured with crops of other
// faces, recording which landmarks each covers (these labels train the visibility
// classifier on the networks' maps).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>

#include "shr/data/occluders.h"
#include "shr/data/sample.h"
#include "shr/model/landmark_layout.h"

namespace shr {

inline constexpr float kViewContext = 1.6f;

struct AugmentationSettings {
  float rotation = 25.0f;     // degrees, uniform in [-r, r]
  float scale = 0.15f;        // log-uniform in [1 / (1 + s), 1 + s]
  float translation = 0.06f;  // fraction of the view side, uniform per axis
  bool mirror = true;         // half of the views
  float colour = 0.25f;       // contrast, brightness and saturation jitter
  float occlusion_probability = 0.5f;
  float occlusion_level_min = 0.03f, occlusion_level_max = 0.30f;  // of the landmark ROI
  OccluderSettings occluders{1, 2.0f};
};

struct FaceView {
  cv::Mat image;  // CV_8UC3 RGB, size x size
  Eigen::Matrix2Xf fps, nfps;  // view pixels
  std::array<bool, kNumFPs> fp_occluded{};  // under an occluder drawn into this view
  std::array<bool, kNumNFPs> nfp_occluded{};
  Eigen::Matrix<float, 2, 3> view_to_image;  // view pixels to the sample's image pixels
};

// The square of `context` times a landmark box's larger side, centred on it.
cv::Rect2f square_crop(const cv::Rect2f& landmark_box, float context = kViewContext);
// The crop of a sample's ground-truth landmarks, in image pixels.
cv::Rect2f landmark_crop(const Sample& sample, float context = kViewContext);

// The plain view: what evaluation sees. Throws std::invalid_argument for a sample without
// an image or ground-truth landmarks, or a size below 16.
FaceView face_view(const Sample& sample, int size, float context = kViewContext);

// An augmented view; the same seed gives the same view. "crop" occluders take their texture
// from `texture_source` (another face; the sample's own image when empty).
FaceView augmented_face_view(const Sample& sample, int size, float context,
                             const AugmentationSettings& settings, uint64_t seed,
                             const cv::Mat& texture_source = cv::Mat());

// The landmark each landmark becomes in a mirrored face (r_* and l_*, contour 1 and 17, ...).
const std::array<int, kNumFPs>& fp_mirror();
const std::array<int, kNumNFPs>& nfp_mirror();

}  // namespace shr
