#include "shr/data/landmark_annotations.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <set>
#include <stdexcept>

#include "shr/common/excerpt.h"
#include "shr/common/input_file.h"
#include "shr/common/limits.h"
#include "shr/data/sample_io.h"

namespace shr {

namespace {

// The tools' origin is the image's corner, half a pixel before our first pixel's centre.
constexpr double kToolOffset = 0.5;

[[noreturn]] void fail(const std::string& file, const std::string& where, const std::string& why) {
  throw std::runtime_error(file + ": " + where + ": " + why);
}

// The 38 landmarks in the order of annotation_labels().
const std::vector<LandmarkId>& annotated_landmarks() {
  static const std::vector<LandmarkId> landmarks = [] {
    std::vector<LandmarkId> out;
    for (int k = 0; k < kNumFPs; ++k) out.push_back({true, k});
    // An NFP that is one point with an FP (same_point lists the FP) goes under the FP's name.
    for (int k = 0; k < kNumNFPs; ++k)
      if (same_point({false, k}).size() == 1) out.push_back({false, k});
    return out;
  }();
  return landmarks;
}

std::string size_text(const cv::Size& s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

}  // namespace

std::string read_annotation_file(const std::string& path) {
  std::optional<std::string> text = read_input_file(path, limits::kMaxAnnotationFileBytes, "an annotation file");
  if (!text) throw std::runtime_error(path + ": cannot read the file");
  return std::move(*text);
}

double tool_coordinate(float ours) { return std::round((ours + kToolOffset) * 1000.0) / 1000.0; }

float our_coordinate(double tool) { return static_cast<float>(tool - kToolOffset); }

const std::vector<std::string>& annotation_labels() {
  static const std::vector<std::string> labels = [] {
    std::vector<std::string> out;
    for (const LandmarkId& l : annotated_landmarks())
      out.emplace_back(l.fp ? fp_layout()[l.index].name : nfp_layout()[l.index].name);
    return out;
  }();
  return labels;
}

std::optional<LandmarkId> annotated_landmark(const std::string& label) {
  const std::vector<std::string>& labels = annotation_labels();
  const auto found = std::find(labels.begin(), labels.end(), label);
  if (found == labels.end()) return std::nullopt;
  return annotated_landmarks()[static_cast<size_t>(found - labels.begin())];
}

void check_annotation(const ImageAnnotation& a, const std::string& file) {
  std::set<std::string> seen;
  for (const AnnotatedPoint& p : a.points) {
    if (!annotated_landmark(p.label))
      fail(file, p.where,
           "label '" + excerpt(p.label) + "' is no landmark of the FP-19 and NFP-21 layouts");
    if (!seen.insert(p.label).second) fail(file, p.where, "landmark '" + p.label + "' is given twice");
    if (!on_image(p.at, a.size)) {
      fail(file, p.where, "landmark '" + p.label + "' lies outside the " + size_text(a.size) +
                              " image");
    }
  }
  for (const std::string& label : annotation_labels())
    if (!seen.count(label)) fail(file, a.where, "landmark '" + label + "' is missing");
}

ImageAnnotation entry_annotation(const std::string& entry) {
  const Sample s = read_dataset_entry(entry);
  if (!s.truth) throw std::runtime_error(entry + ": has no ground truth to annotate");
  ImageAnnotation a;
  a.image = std::filesystem::path(entry_image(entry)).filename().string();
  a.size = s.image.size();
  const std::vector<std::string>& labels = annotation_labels();
  for (size_t i = 0; i < labels.size(); ++i) {
    const LandmarkId& l = annotated_landmarks()[i];
    a.points.push_back({labels[i], (l.fp ? s.truth->fps : s.truth->nfps).col(l.index),
                        is_occluded(*s.truth, l), labels[i]});
  }
  a.where = entry;
  return a;
}

std::map<std::string, std::string> entries_by_image(const std::string& dir) {
  std::map<std::string, std::string> entries;
  for (const std::string& entry : list_dataset(dir)) {
    const std::string image = std::filesystem::path(entry_image(entry)).filename().string();
    const auto [at, added] = entries.emplace(image, entry);
    if (!added)
      throw std::runtime_error(dir + ": " + at->second + " and " + entry + " both use the image " + image);
  }
  return entries;
}

AnnotationCorrection annotation_correction(const std::string& entry, const ImageAnnotation& a,
                                           const std::string& file) {
  check_annotation(a, file);
  const Sample s = read_dataset_entry(entry);
  if (!s.truth) throw std::runtime_error(entry + ": has no ground truth to correct");
  if (a.size != s.image.size())
    fail(file, a.where, "is " + size_text(a.size) + ", the dataset's image is " + size_text(s.image.size()));
  AnnotationCorrection c{*s.truth, {}};
  float total = 0;
  for (const AnnotatedPoint& p : a.points) {
    const LandmarkId l = *annotated_landmark(p.label);
    const float moved = (p.at - (l.fp ? c.truth.fps : c.truth.nfps).col(l.index)).norm();
    if (moved > kUnmovedWithin) {
      apply_edit(c.truth, {l, p.at}, a.size);
      ++c.changes.moved;
      total += moved;
      c.changes.largest_move = std::max(c.changes.largest_move, moved);
    }
    if (p.occluded == is_occluded(c.truth, l)) continue;
    if (!keeps_occlusion_flags(entry))
      fail(file, p.where, "landmark '" + p.label + "' is marked occluded, but " + entry +
                              " (a 300-W .pts) keeps no occlusion flags");
    apply_edit(c.truth, {l, std::nullopt}, a.size);
    ++c.changes.toggled;
  }
  if (c.changes.moved) c.changes.mean_move = total / static_cast<float>(c.changes.moved);
  return c;
}

}  // namespace shr
