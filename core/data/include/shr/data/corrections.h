// Corrections of a sample's ground truth by an annotator: a list of edits (a true landmark
// moved, its occluded flag toggled) with undo and redo, applied to the truth the sample was
// read with, and saved back to the sample's own file atomically — the sample's JSON, or for a
// 300-W entry a .pts in the 300-W format — the entry's original kept beside it the first time.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "shr/data/sample.h"

namespace shr {

// One landmark of the layouts (landmark_layout.h): FP k (0-18) or NFP k (0-20).
struct LandmarkId {
  bool fp = true;  // else an NFP
  int index = 0;
  bool operator==(const LandmarkId& o) const { return fp == o.fp && index == o.index; }
};

// One edit: the landmark moved to `moved_to` (image pixels), or, without it, its occluded
// flag toggled (occluded becomes visible, visible becomes externally occluded).
struct LandmarkEdit {
  LandmarkId landmark;
  std::optional<Eigen::Vector2f> moved_to;
};

// The landmarks that are one 300-W point with `l` (the chin and the nose tip are an FP and an
// NFP): an edit of one is an edit of all. `l` first.
std::vector<LandmarkId> same_point(const LandmarkId& l);

// Whether the truth says `l` is hidden (self- or externally occluded); false without flags.
bool is_occluded(const GroundTruth& truth, const LandmarkId& l);

// Whether a point lies on the image's pixels: pixel centres run from 0 to size - 1, and a
// landmark may lie anywhere on the pixels, up to half a pixel past the outer centres.
bool on_image(const Eigen::Vector2f& p, const cv::Size& image);

// Applies `edit` to `truth` (flags are created, all visible, where the truth has none).
// Throws std::invalid_argument naming the landmark when it does not exist, or when the
// point is not finite or lies outside `image`.
void apply_edit(GroundTruth& truth, const LandmarkEdit& edit, const cv::Size& image);

// The edit list of one sample. truth() is the original with the first applied() edits.
class Corrections {
 public:
  Corrections(GroundTruth original, cv::Size image);
  // Applies the edit and drops what could be redone; throws as apply_edit (nothing changes).
  void add(const LandmarkEdit& edit);
  bool undo();  // false when there is nothing to undo
  bool redo();  // false when there is nothing to redo
  const GroundTruth& truth() const { return truth_; }
  int applied() const { return static_cast<int>(applied_); }
  int redoable() const { return static_cast<int>(edits_.size() - applied_); }

 private:
  void replay();
  GroundTruth original_, truth_;
  cv::Size image_;
  std::vector<LandmarkEdit> edits_;
  size_t applied_ = 0;
};

// The 68 points `ibug` with the points of each FP and NFP moved by the difference between
// `truth` and what they give now (an eye or mouth centre's points all move by its shift, so
// that fps_from_ibug68 and nfps_from_ibug68 of the result give the truth's landmarks).
Eigen::Matrix2Xf corrected_ibug68(const Eigen::Matrix2Xf& ibug, const GroundTruth& truth);

// Where a corrected entry keeps its original: NAME.orig.pts beside NAME.pts, ID.orig.json
// beside ID.json. Dataset listings skip such files.
std::string kept_original_path(const std::string& entry);
bool is_kept_original(const std::string& path);
// Whether the entry was corrected (its original is kept beside it).
bool is_corrected(const std::string& entry);

// Writes `truth` into the entry (a .pts or a sample .json, read_dataset_entry's paths)
// atomically, first keeping the original when none is kept yet. A .pts keeps no occlusion
// flags: a truth with flags throws std::invalid_argument naming the entry, as does any other
// extension; a file that cannot be written throws std::runtime_error, leaving it as it was.
void save_correction(const std::string& entry, const GroundTruth& truth);

// Whether the entry's format keeps occlusion flags (a sample JSON does, a .pts does not).
bool keeps_occlusion_flags(const std::string& entry);

}  // namespace shr
