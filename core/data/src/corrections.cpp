#include "shr/data/corrections.h"

#include <filesystem>
#include <stdexcept>

#include "shr/common/atomic_file.h"
#include "shr/common/input_file.h"
#include "shr/common/limits.h"
#include "shr/data/ibug_pts.h"
#include "shr/data/sample_io.h"

namespace shr {

namespace {

namespace fs = std::filesystem;

std::vector<int> ibug_points(const LandmarkId& l) {
  return l.fp ? fp_layout()[l.index].ibug : std::vector<int>{nfp_layout()[l.index].ibug};
}

std::string landmark_text(const LandmarkId& l) {
  return std::string(l.fp ? "FP " : "NFP ") + std::to_string(l.index);
}

template <int N>
void toggle(std::optional<Visibility<N>>& flags, int i, bool occluded) {
  if (!flags) flags = Visibility<N>{};
  flags->externally_occluded[i] = !occluded;
  if (occluded) flags->self_occluded[i] = false;  // the annotator sees it: hidden by nothing
}

std::string file_bytes(const std::string& path) {
  std::optional<std::string> bytes = read_input_file(path, limits::kMaxJsonFileBytes, "a dataset entry");
  if (!bytes) throw std::runtime_error(path + ": cannot read the entry");
  return std::move(*bytes);
}

}  // namespace

std::vector<LandmarkId> same_point(const LandmarkId& l) {
  std::vector<LandmarkId> out{l};
  const std::vector<int> points = ibug_points(l);
  for (const bool fp : {true, false}) {
    for (int k = 0; k < (fp ? kNumFPs : kNumNFPs); ++k) {
      const LandmarkId other{fp, k};
      if (!(other == l) && ibug_points(other) == points) out.push_back(other);
    }
  }
  return out;
}

bool is_occluded(const GroundTruth& truth, const LandmarkId& l) {
  if (l.fp) return truth.fp_visibility && !truth.fp_visibility->visible(l.index);
  return truth.nfp_visibility && !truth.nfp_visibility->visible(l.index);
}

bool on_image(const Eigen::Vector2f& p, const cv::Size& image) {
  return p.allFinite() && p.x() >= -0.5f && p.y() >= -0.5f && p.x() <= image.width - 0.5f &&
         p.y() <= image.height - 0.5f;
}

void apply_edit(GroundTruth& truth, const LandmarkEdit& edit, const cv::Size& image) {
  const LandmarkId& l = edit.landmark;
  if (l.index < 0 || l.index >= (l.fp ? kNumFPs : kNumNFPs))
    throw std::invalid_argument(landmark_text(l) + ": no such landmark");
  if (edit.moved_to) {
    const Eigen::Vector2f p = *edit.moved_to;
    if (!on_image(p, image)) {
      throw std::invalid_argument(landmark_text(l) + ": (" + std::to_string(p.x()) + ", " +
                                  std::to_string(p.y()) + ") lies outside the " +
                                  std::to_string(image.width) + "x" +
                                  std::to_string(image.height) + " image");
    }
  }
  const bool occluded = is_occluded(truth, l);
  for (const LandmarkId& m : same_point(l)) {
    if (edit.moved_to) {
      (m.fp ? truth.fps : truth.nfps).col(m.index) = *edit.moved_to;
    } else if (m.fp) {
      toggle(truth.fp_visibility, m.index, occluded);
    } else {
      toggle(truth.nfp_visibility, m.index, occluded);
    }
  }
}

Corrections::Corrections(GroundTruth original, cv::Size image)
    : original_(std::move(original)), truth_(original_), image_(image) {}

void Corrections::add(const LandmarkEdit& edit) {
  GroundTruth edited = truth_;
  apply_edit(edited, edit, image_);  // throws before anything changes
  edits_.resize(applied_);
  edits_.push_back(edit);
  applied_ = edits_.size();
  truth_ = std::move(edited);
}

bool Corrections::undo() {
  if (applied_ == 0) return false;
  --applied_;
  replay();
  return true;
}

bool Corrections::redo() {
  if (applied_ == edits_.size()) return false;
  apply_edit(truth_, edits_[applied_++], image_);
  return true;
}

// The original with the applied edits, in order: a toggle's result depends on what came before.
void Corrections::replay() {
  truth_ = original_;
  for (size_t i = 0; i < applied_; ++i) apply_edit(truth_, edits_[i], image_);
}

Eigen::Matrix2Xf corrected_ibug68(const Eigen::Matrix2Xf& ibug, const GroundTruth& truth) {
  Eigen::Matrix2Xf out = ibug;
  for (const bool fp : {true, false}) {
    const Eigen::Matrix2Xf now = fp ? fps_from_ibug68(out) : nfps_from_ibug68(out);
    const Eigen::Matrix2Xf& wanted = fp ? truth.fps : truth.nfps;
    for (int k = 0; k < now.cols(); ++k) {
      const Eigen::Vector2f shift = wanted.col(k) - now.col(k);
      if (shift.isZero()) continue;
      for (int one_based : ibug_points({fp, k})) out.col(one_based - 1) += shift;
    }
  }
  return out;
}

std::string kept_original_path(const std::string& entry) {
  const fs::path p(entry);
  return (p.parent_path() / (p.stem().string() + ".orig" + p.extension().string())).string();
}

bool is_kept_original(const std::string& path) {
  return fs::path(path).stem().extension() == ".orig";
}

bool is_corrected(const std::string& entry) {
  return fs::is_regular_file(fs::symlink_status(kept_original_path(entry)));
}

bool keeps_occlusion_flags(const std::string& entry) {
  return fs::path(entry).extension() == ".json";
}

void save_correction(const std::string& entry, const GroundTruth& truth) {
  const std::string extension = fs::path(entry).extension().string();
  if (extension != ".pts" && extension != ".json")
    throw std::invalid_argument(entry + ": only a sample .json or a 300-W .pts can be corrected");
  if (extension == ".pts" && (truth.fp_visibility || truth.nfp_visibility))
    throw std::invalid_argument(entry + ": a 300-W .pts file keeps no occlusion flags");
  const std::string original = kept_original_path(entry);
  const fs::file_status kept = fs::symlink_status(original);
  if (fs::exists(kept) && !fs::is_regular_file(kept))  // never follow a link planted there
    throw std::runtime_error(original + ": is not a file of the original landmarks (" +
                             (fs::is_symlink(kept) ? "a symbolic link" : "not a regular file") +
                             "): remove it to correct " + entry);
  if (!fs::exists(kept)) {
    const std::string bytes = file_bytes(entry);
    write_file_atomically(original, [&](std::ostream& out) { out << bytes; });
  }
  if (extension == ".pts") {
    write_pts(entry, corrected_ibug68(read_pts(entry), truth));
  } else {
    write_sample_truth(entry, truth);
  }
}

}  // namespace shr
