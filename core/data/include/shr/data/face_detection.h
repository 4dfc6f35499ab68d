// Finding the face in a photo (the face ROI the detector networks crop around), with the
// Viola-Jones cascades Debian ships in opencv-data, and the crop a heatmap network is given.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "shr/data/face_view.h"

namespace shr {


// OpenCV's frontal-face cascade (haarcascade_frontalface_alt2.xml) in opencv-data's folder;
// SHR_FACE_CASCADE overrides it.
std::string default_face_cascade();

// Every face the cascade finds in an RGB image (face_detector.h's haar_face_detector). Throws
// std::runtime_error naming the cascade file when it does not load.
std::vector<cv::Rect> detect_faces(const cv::Mat& rgb, const std::string& cascade = default_face_cascade());

// What a photo's reader throws when the face detector finds no face in it (of an annotated
// entry: none that matches the annotation), with the photo, so that the viewer can show it and
// let the user give the face's box, and an annotated entry's occluded share, so that the
// tables count the face at its level.
class NoFaceFound : public std::runtime_error {
 public:
  NoFaceFound(const std::string& what, cv::Mat rgb, std::optional<float> occlusion = std::nullopt)
      : std::runtime_error(what), image(std::move(rgb)), occlusion(occlusion) {}
  cv::Mat image;  // RGB; may be empty
  std::optional<float> occlusion;
};

// Where a face detector's box puts the landmark box (brows to chin, ear to ear: the box of the
// FPs and NFPs): its side, sqrt(w h), in face box sides (the box's larger side), and how far its
// centre lies below the face box's, in face box sides.
struct FaceBoxOffsets {
  float side = 1, drop = 0;
};

// The cascade's: measured on the 1,076 faces of ../shared/data/300w it finds (of 1,207), the
// landmark box's side is 0.93 face box sides (sd 0.10) and its centre 0.15 sides lower (with
// the landmark box's larger side, which network_crop scales; by sqrt(w h), `shr measure-boxes
// ... --split train` gives 0.886 and 0.148 on the 914 of 1,018 training faces it finds).
inline constexpr float kCascadeLandmarkSide = 0.93f, kCascadeLandmarkDrop = 0.15f;
inline constexpr FaceBoxOffsets kCascadeOffsets{kCascadeLandmarkSide, kCascadeLandmarkDrop};

// The landmark box (a square) a face box puts the landmarks in, and its inverse: the face box
// (a square) a detector with those offsets would give for a landmark box.
cv::Rect2f landmark_box_of_face(const cv::Rect2f& face, FaceBoxOffsets offsets = kCascadeOffsets);
cv::Rect2f face_box_of_landmarks(const cv::Rect2f& landmark_box, FaceBoxOffsets offsets);

// The offsets of pairs of (face box, true landmark box): the medians of each face's side ratio
// and drop (a few faces the detector boxes badly move a median little). Throws
// std::invalid_argument when there are none.
FaceBoxOffsets measure_face_box_offsets(const std::vector<std::pair<cv::Rect2f, cv::Rect2f>>& face_and_landmarks);

float box_iou(const cv::Rect2f& a, const cv::Rect2f& b);

// Whether a detector's box finds an annotated face whatever the detector's box convention (the
// rule of the detection report, shr measure-boxes): its centre lies inside the true landmark
// box and its side (the larger) is 0.5 to 2.5 times the box's, sqrt(w h).
bool box_finds_face(const cv::Rect2f& face_box, const cv::Rect2f& true_landmark_box);

// The face of a ground-truth annotation among a detector's faces, as 300-W's evaluations choose
// it: the face whose landmark box (by the detector's offsets) overlaps the true landmark box
// best, if by at least kMatchingIou; nullopt when none does (the detector missed that face).
// 0.3: a face box mapped by the median offsets still varies 0.10 sides per face, and more for
// profile faces, whose landmark box is narrow; another face's box in the photo overlaps the
// annotated one's hardly at all.
inline constexpr float kMatchingIou = 0.3f;
std::optional<cv::Rect2f> matching_face(const std::vector<cv::Rect2f>& faces, FaceBoxOffsets offsets,
                                        const cv::Rect2f& true_landmark_box);

// Checks a landmark box (given by a flag or a file, or detected) before any pixel arithmetic
// in int: finite, a positive size, x and y within +-limits::kMaxCoordinate, and the crop
// network_crop makes of it at most limits::kMaxImageSide a side. Throws std::runtime_error
// "WHAT (X Y W H) ..." saying which.
void check_landmark_box(const cv::Rect2f& landmark_box, float context, const std::string& what);

// The square the networks see, in whole image pixels: `context` times the larger side of the
// landmark box (face_view.h's square_crop: the networks were trained on such views); it may
// reach past the image, whose outside reads as black. Checks the box first (check_landmark_box).
cv::Rect network_crop(const cv::Rect2f& landmark_box, float context = kViewContext);

// The pixels of `box` (zero where it leaves the image).
cv::Mat crop_with_border(const cv::Mat& image, const cv::Rect& box);

}  // namespace shr
