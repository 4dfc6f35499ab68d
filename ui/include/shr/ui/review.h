// The annotators' review of a dataset: every sample registered in the background, one row
// of scores and errors each, sortable; failures by a chosen metric and threshold; flags with
// notes, kept in a CSV file that is written whenever they change and read back on opening.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "shr/data/review_flags.h"
#include "shr/evaluation/failure_causes.h"
#include "shr/ui/review_metric.h"
#include "shr/ui/sample_source.h"

namespace shr::ui {

// What registering one sample gave (the engine's policy at the time).
struct ReviewRow {
  int index = 0;
  std::string id;
  bool done = false;     // registered (or failed to load): the metrics below are final
  std::string problem;   // why there are no metrics: no maps, a file that did not load, ...
  std::optional<float> s_best, s_fp_vis;
  std::optional<float> nrme_best, nrme_fp_all, nrme_fp_vis;  // with a true pose
  std::optional<int> visibility_errors;  // FPs whose decision disagrees with the truth
  // With true FPs, the paper's Table 2 as `shr register` gives it (evaluation.h, summary.h):
  // the mean FP error over ω of FP-net's detections, of FP-net+SHR's landmarks, of dlib's
  // (where the source has that baseline).
  std::optional<float> nme_fp_net, nme_shr, nme_dlib;
  std::optional<float> occluded;  // the share of the 19 FPs the truth says are hidden
  std::optional<Eigen::Vector3f> pose;  // yaw, pitch, roll in degrees
  bool pose_from_truth = false;         // the true pose's, else the best hypothesis's
  // What SHR changed against FP(Vis): the best hypothesis's projected-FP NME, NRME (with a
  // true pose) and s minus FP(Vis)'s.
  std::optional<float> delta_nme, delta_nrme, delta_s;
  FailureCauses causes;  // failure_causes.h
  bool flagged = false;
  std::string note;
  bool corrected = false;  // its truth was corrected by hand (corrections.h)
};

// A row from the scene the viewer would show for it; `baseline_fps` are dlib's (2 x 19) when
// the source has them.
ReviewRow review_row(int index, const Scene& scene,
                     const std::optional<Eigen::Matrix2Xf>& baseline_fps = std::nullopt,
                     const FailureCauseSettings& cause_settings = {});

// The methods whose landmarks failed (NME above the paper's kFailureNme), of "FP-net", "SHR"
// and "dlib".
std::vector<std::string> landmark_failures(const ReviewRow& row);

// The table's columns, for sorting; each metric is one of them.
enum class ReviewColumn {
  Index, Id, ScoreBest, NrmeBest, NrmeFpVis, VisibilityErrors, Flag,
  NmeFpNet, NmeShr, NmeDlib, Failures, Occluded, Yaw, Pitch, Roll,
  DeltaNme, DeltaNrme, DeltaS, Causes,
};
ReviewColumn metric_column(ReviewMetric m);
// A column's value (the sort key: a count for Failures and Causes); nullopt when unknown.
std::optional<float> column_value(const ReviewRow& row, ReviewColumn c);
std::optional<float> metric_value(const ReviewRow& row, ReviewMetric m);

// Rows without the metric are never failures; with `cause`, rows without that tag neither.
bool is_failure(const ReviewRow& row, ReviewMetric m, float threshold,
                std::optional<FailureCause> cause = std::nullopt);
// The next failing row after `from` (forward) or before it, by index, not wrapping; nullopt
// when there is none that way.
std::optional<int> next_failure(const std::vector<ReviewRow>& rows, int from, bool forward,
                                ReviewMetric m, float threshold,
                                std::optional<FailureCause> cause = std::nullopt);

// Row indices ordered by a column; rows without a value go last either way; ties by index.
// With `cause`, only the rows with that tag.
std::vector<int> sorted_rows(const std::vector<ReviewRow>& rows, ReviewColumn column,
                             bool ascending, std::optional<FailureCause> cause = std::nullopt);

// The CSV file: a header, then one row per sample (id, flag, note, metrics, empty when
// unknown; the cause tags' keys joined by ';'; corrected, 0 or 1). Notes are quoted as RFC
// 4180 says.
std::string review_csv(const std::vector<ReviewRow>& rows);
// The flags and notes read back: parse_review_flags (shr/data/review_flags.h).

// Registers every sample of a source on a worker thread, one row at a time; the rows can be
// read (a copy) while it runs. Flags and notes are set here and saved to `csv_path` at once.
class DatasetReview {
 public:
  // `source` is the worker's own (sources are not shared across threads). The flags of an
  // existing `csv_path` are read first; a file that does not parse throws.
  DatasetReview(std::unique_ptr<SampleSource> source, std::string csv_path,
                FailureCauseSettings cause_settings = {});
  ~DatasetReview();
  DatasetReview(const DatasetReview&) = delete;
  DatasetReview& operator=(const DatasetReview&) = delete;

  std::vector<ReviewRow> rows() const;
  int registered() const { return registered_; }
  int size() const { return size_; }
  bool finished() const { return registered_ == size_; }
  void wait() const;  // until every sample is registered
  const std::string& csv_path() const { return csv_path_; }
  PolicyKind policy() const { return policy_; }  // what it registers with

  // Throw std::runtime_error when the CSV cannot be written (the change is kept).
  void set_flag(int index, bool flagged);
  void set_note(int index, const std::string& note);
  // The row of sample `index` from a scene registered elsewhere (the viewer's, after a
  // correction), the flag and note kept; saved as set_flag saves.
  void update(int index, const Scene& scene);
  void save() const;

 private:
  void run();
  std::optional<Eigen::Matrix2Xf> baseline_fps(const Sample& sample) const;
  void store(int index, ReviewRow row);
  std::unique_ptr<SampleSource> source_;
  std::string csv_path_;
  FailureCauseSettings cause_settings_;
  PolicyKind policy_;
  int size_ = 0;
  mutable std::mutex mutex_;
  std::vector<ReviewRow> rows_;
  std::atomic<int> registered_{0};
  std::atomic<bool> stop_{false};
  std::thread worker_;
};

}  // namespace shr::ui
