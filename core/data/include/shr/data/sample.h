// A Sample: one face image with its confidence maps, its face ROI and, when known, the
// ground truth. Synthetic samples know everything; a 300-W photo knows its landmarks only.
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "shr/data/confidence_maps.h"
#include "shr/model/landmark_layout.h"
#include "shr/model/weak_perspective.h"

namespace shr {

// An external occluder (the paper's Fig. 4 patches), in image pixels.
struct Occluder {
  cv::Rect2f rect;
  std::string texture;  // "solid", "noise" or "crop"
};

struct PoseTruth {
  WeakPerspective camera;
  float yaw = 0, pitch = 0, roll = 0;  // degrees, weak_perspective.h conventions
};

// Per-landmark visibility, split as the paper needs it: self-occlusion (out-of-plane rotation)
// and external occlusion (an occluder). A landmark is visible when neither holds.
template <int N>
struct Visibility {
  std::array<bool, N> self_occluded{};
  std::array<bool, N> externally_occluded{};
  bool visible(int i) const { return !self_occluded[i] && !externally_occluded[i]; }
};

struct GroundTruth {
  Eigen::Matrix2Xf fps;   // 2 x 19, image pixels
  Eigen::Matrix2Xf nfps;  // 2 x 21
  std::optional<PoseTruth> pose;
  Eigen::VectorXf identity;    // shape coefficients (empty: the generic model)
  Eigen::VectorXf expression;  // expression coefficients (empty: none)
  std::optional<Visibility<kNumFPs>> fp_visibility;
  std::optional<Visibility<kNumNFPs>> nfp_visibility;
  std::vector<Occluder> occluders;
  std::string model;  // the model the sample was made with: "default" or a file path
};

// Throws std::invalid_argument naming the field ("truth.fps point 3 ...") when the truth is no
// face's: landmarks or a translation not finite or past limits::kMaxCoordinate, coefficients
// not finite or more than limits::kMaxBasisComponents, a pose scale not positive, a rotation
// that is none (a reflection). What the sample reader checks, for a truth made otherwise.
void validate(const GroundTruth& truth);

struct Sample {
  std::string id;
  cv::Mat image;                           // CV_8UC3, RGB
  std::optional<ConfidenceMaps> fp_maps;   // H_a
  std::optional<ConfidenceMaps> nfp_maps;  // H_b
  Eigen::VectorXf fp_feature;  // FP-net's retrieval feature f_M of the crop (empty: none)
  cv::Rect2f roi;  // the face ROI: the bounding box of the ground-truth FPs and NFPs
  std::optional<GroundTruth> truth;
  std::string provenance;  // JSON text: what made the sample (generator, seed, settings)

  // ω, the paper's normaliser: the square root of the face ROI's area.
  float omega() const { return std::sqrt(roi.width * roi.height); }
};

// What the provenance says of the sample's maps: {"maps": {KEY: "text", ...}} (a network run
// records the files its maps go with there); empty when it says nothing.
std::string maps_provenance(const Sample& sample, const std::string& key);

// The landmark box the sample's maps were detected around: its provenance's landmark_box (the
// face detector's, or the one the user gave) where it records one, else the ROI.
cv::Rect2f face_box(const Sample& sample);

// The landmark boxes of every face the face detector found in the sample's photo (its
// provenance's "faces"), the one its maps were made of among them; empty where none is
// recorded.
std::vector<cv::Rect2f> detected_landmark_boxes(const Sample& sample);
// Another face than the one registered whose landmark box holds `at` (the smallest such,
// where boxes nest), for a click to choose; nullopt where none does.
std::optional<cv::Rect2f> other_detected_face_at(const Sample& sample, const cv::Point2f& at);

// Where a sample's landmark box came from (its provenance's box_from: "detected", "not found",
// "truth", "given"), or "" for a sample that came with its maps.
std::string box_from(const Sample& sample);
// The face detector found no face that matches the annotation: the entry has no maps and is
// not registered (shr maps writes it so, for the tables to count it).
inline constexpr const char* kNoDetection = "not found";

// The bounding box of a set of 2D points (2 x N).
cv::Rect2f bounding_box(const Eigen::Matrix2Xf& points);

// The ROI of ground-truth landmarks: the box of the FPs and NFPs together.
cv::Rect2f landmark_roi(const Eigen::Matrix2Xf& fps, const Eigen::Matrix2Xf& nfps);

}  // namespace shr
