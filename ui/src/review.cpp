#include "shr/ui/review.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "shr/common/atomic_file.h"
#include "shr/common/csv.h"
#include "shr/data/corrections.h"
#include "shr/evaluation/metrics.h"

namespace shr::ui {

namespace {

// The best hypothesis's figure minus FP(Vis)'s, where both are known.
std::optional<float> change(const std::optional<float>& best, const std::optional<float>& fp_vis) {
  if (!best || !fp_vis) return std::nullopt;
  return *best - *fp_vis;
}

// The metrics that need the truth's landmarks (the paper's Table 2) and its visibility.
void add_landmark_figures(const Sample& s, const Evaluation& e,
                          const std::optional<Eigen::Matrix2Xf>& baseline_fps, ReviewRow& row) {
  if (!s.truth || !e.fp_net_errors.size()) return;
  row.nme_fp_net = e.fp_net_errors.mean();
  row.nme_shr = e.shr_errors.mean();
  if (baseline_fps) row.nme_dlib = point_errors(*baseline_fps, s.truth->fps, s.omega()).mean();
  if (s.truth->fp_visibility)
    row.occluded = static_cast<float>(std::count(e.occluded.begin(), e.occluded.end(), true)) / kNumFPs;
}

}  // namespace

ReviewRow review_row(int index, const Scene& scene, const std::optional<Eigen::Matrix2Xf>& baseline_fps,
                     const FailureCauseSettings& cause_settings) {
  ReviewRow row;
  row.index = index;
  row.id = scene.sample.id;
  row.done = true;
  row.corrected = !scene.entry.empty() && is_corrected(scene.entry);
  if (!scene.registration || !scene.registration->registered) {
    const bool maps = scene.sample.fp_maps && scene.sample.nfp_maps;
    row.problem = !maps && !scene.no_face_found ? "no maps: nothing to register"
                  : scene.note.empty()               ? "not registered"
                                                     : scene.note;
    row.causes.set(static_cast<size_t>(FailureCause::NoFaceFound), scene.no_face_found);
    return row;
  }
  const Registration& r = *scene.registration;
  const Evaluation& e = r.figures;
  const Sample& s = scene.sample;
  row.s_best = e.best.s;
  if (e.fp_vis.valid) row.s_fp_vis = e.fp_vis.s;
  row.nrme_best = e.best.nrme;
  row.nrme_fp_all = e.fp_all.nrme;
  row.nrme_fp_vis = e.fp_vis.nrme;
  row.visibility_errors = e.visibility_errors;
  add_landmark_figures(s, e, baseline_fps, row);
  row.pose_from_truth = s.truth && s.truth->pose;
  if (row.pose_from_truth) {
    row.pose = Eigen::Vector3f(s.truth->pose->yaw, s.truth->pose->pitch, s.truth->pose->roll);
  } else if (r.trace.best.valid) {
    row.pose = r.trace.best.pose.angles();
  }
  row.delta_nme = change(e.best.nme, e.fp_vis.nme);
  row.delta_nrme = change(e.best.nrme, e.fp_vis.nrme);
  row.delta_s = change(row.s_best, row.s_fp_vis);
  row.causes = failure_causes(s, *r.registered, r.trace, e, cause_settings);
  return row;
}

std::vector<std::string> landmark_failures(const ReviewRow& row) {
  std::vector<std::string> names;
  const auto add = [&](const std::optional<float>& nme, const char* name) {
    if (nme && landmark_failure(*nme)) names.emplace_back(name);
  };
  add(row.nme_fp_net, "FP-net");
  add(row.nme_shr, "SHR");
  add(row.nme_dlib, "dlib");
  return names;
}

namespace {

struct MetricInfo {
  const char* name;
  ReviewColumn column;
  bool below;
  float threshold;
};

// The metrics in ReviewMetric's order.
constexpr MetricInfo kMetrics[kReviewMetrics] = {
    {"NRME (SHR) above", ReviewColumn::NrmeBest, false, 0.02f},
    {"NRME FP(Vis) above", ReviewColumn::NrmeFpVis, false, 0.02f},
    {"s (SHR) below", ReviewColumn::ScoreBest, true, 0.3f},
    {"visibility errors above", ReviewColumn::VisibilityErrors, false, 0.0f},
    {"NME (FP-net+SHR) above", ReviewColumn::NmeShr, false, kFailureNme},
    {"NME (FP-net) above", ReviewColumn::NmeFpNet, false, kFailureNme},
    {"NME (dlib) above", ReviewColumn::NmeDlib, false, kFailureNme},
    {"dNME (SHR - FP(Vis)) above", ReviewColumn::DeltaNme, false, 0.0f},
    {"dNRME (SHR - FP(Vis)) above", ReviewColumn::DeltaNrme, false, 0.0f},
    {"ds (SHR - FP(Vis)) below", ReviewColumn::DeltaS, true, 0.0f},
};

const MetricInfo& info(ReviewMetric m) { return kMetrics[static_cast<int>(m)]; }

std::optional<float> count(int n) { return static_cast<float>(n); }

std::optional<float> angle(const ReviewRow& row, int axis) {
  if (!row.pose) return std::nullopt;
  return (*row.pose)[axis];
}

}  // namespace

const char* review_metric_name(ReviewMetric m) { return info(m).name; }
bool fails_below(ReviewMetric m) { return info(m).below; }
float default_threshold(ReviewMetric m) { return info(m).threshold; }
ReviewColumn metric_column(ReviewMetric m) { return info(m).column; }

std::optional<float> column_value(const ReviewRow& row, ReviewColumn c) {
  switch (c) {
    case ReviewColumn::Index:
    case ReviewColumn::Id:
      return static_cast<float>(row.index);
    case ReviewColumn::ScoreBest:
      return row.s_best;
    case ReviewColumn::NrmeBest:
      return row.nrme_best;
    case ReviewColumn::NrmeFpVis:
      return row.nrme_fp_vis;
    case ReviewColumn::VisibilityErrors:
      if (row.visibility_errors) return count(*row.visibility_errors);
      return std::nullopt;
    case ReviewColumn::Flag:
      return row.flagged ? 1.0f : 0.0f;
    case ReviewColumn::NmeFpNet:
      return row.nme_fp_net;
    case ReviewColumn::NmeShr:
      return row.nme_shr;
    case ReviewColumn::NmeDlib:
      return row.nme_dlib;
    case ReviewColumn::Failures:
      if (!row.nme_fp_net) return std::nullopt;
      return count(static_cast<int>(landmark_failures(row).size()));
    case ReviewColumn::Occluded:
      return row.occluded;
    case ReviewColumn::Yaw:
      return angle(row, 0);
    case ReviewColumn::Pitch:
      return angle(row, 1);
    case ReviewColumn::Roll:
      return angle(row, 2);
    case ReviewColumn::DeltaNme:
      return row.delta_nme;
    case ReviewColumn::DeltaNrme:
      return row.delta_nrme;
    case ReviewColumn::DeltaS:
      return row.delta_s;
    case ReviewColumn::Causes:
      if (!row.done) return std::nullopt;
      return count(static_cast<int>(row.causes.count()));
  }
  return std::nullopt;
}

std::optional<float> metric_value(const ReviewRow& row, ReviewMetric m) {
  return column_value(row, metric_column(m));
}

namespace {

bool has_cause(const ReviewRow& row, std::optional<FailureCause> cause) {
  return !cause || row.causes[static_cast<size_t>(*cause)];
}

}  // namespace

bool is_failure(const ReviewRow& row, ReviewMetric m, float threshold, std::optional<FailureCause> cause) {
  const std::optional<float> v = metric_value(row, m);
  if (!v || !has_cause(row, cause)) return false;
  return fails_below(m) ? *v < threshold : *v > threshold;
}

std::optional<int> next_failure(const std::vector<ReviewRow>& rows, int from, bool forward,
                                ReviewMetric m, float threshold, std::optional<FailureCause> cause) {
  const int n = static_cast<int>(rows.size());
  for (int i = forward ? from + 1 : from - 1; i >= 0 && i < n; i += forward ? 1 : -1) {
    if (is_failure(rows[static_cast<size_t>(i)], m, threshold, cause)) return i;
  }
  return std::nullopt;
}

namespace {

// The columns of earlier versions first: their files still read (review_flags.h).
constexpr const char* kCsvHeader =
    "id,flagged,note,s_shr,s_fp_vis,nrme_shr,nrme_fp_all,nrme_fp_vis,visibility_errors,"
    "nme_fp_net,nme_shr,nme_dlib,landmark_failures,occluded,yaw,pitch,roll,pose_from,"
    "delta_nme,delta_nrme,delta_s,causes,corrected";

std::string joined(const std::vector<std::string>& words, char separator) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : std::string(1, separator)) + w;
  return text;
}

std::vector<std::string> cause_keys(const FailureCauses& causes) {
  std::vector<std::string> keys;
  for (int c = 0; c < kFailureCauses; ++c)
    if (causes[static_cast<size_t>(c)]) keys.emplace_back(failure_cause_key(static_cast<FailureCause>(c)));
  return keys;
}

}  // namespace

std::vector<int> sorted_rows(const std::vector<ReviewRow>& rows, ReviewColumn column,
                             bool ascending, std::optional<FailureCause> cause) {
  std::vector<int> order;
  for (size_t i = 0; i < rows.size(); ++i)
    if (has_cause(rows[i], cause)) order.push_back(static_cast<int>(i));
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const ReviewRow &ra = rows[static_cast<size_t>(a)], &rb = rows[static_cast<size_t>(b)];
    if (column == ReviewColumn::Id && ra.id != rb.id) return ascending ? ra.id < rb.id : ra.id > rb.id;
    const std::optional<float> va = column_value(ra, column), vb = column_value(rb, column);
    if (!va || !vb) return va.has_value() && !vb.has_value();
    if (*va == *vb) return a < b;
    return ascending ? *va < *vb : *va > *vb;
  });
  return order;
}

std::string review_csv(const std::vector<ReviewRow>& rows) {
  std::string csv = std::string(kCsvHeader) + "\n";
  for (const ReviewRow& r : rows) {
    const auto value = [&](ReviewColumn c) { return csv_number(column_value(r, c)) + ","; };
    csv += csv_quoted(r.id) + "," + (r.flagged ? "1" : "0") + "," + csv_quoted(r.note) + "," +
           value(ReviewColumn::ScoreBest) + csv_number(r.s_fp_vis) + "," + value(ReviewColumn::NrmeBest) +
           csv_number(r.nrme_fp_all) + "," + value(ReviewColumn::NrmeFpVis) +
           value(ReviewColumn::VisibilityErrors) + value(ReviewColumn::NmeFpNet) +
           value(ReviewColumn::NmeShr) + value(ReviewColumn::NmeDlib) +
           joined(landmark_failures(r), ';') + "," + value(ReviewColumn::Occluded) +
           value(ReviewColumn::Yaw) + value(ReviewColumn::Pitch) + value(ReviewColumn::Roll) +
           (r.pose ? (r.pose_from_truth ? "truth" : "fit") : "") + "," +
           value(ReviewColumn::DeltaNme) + value(ReviewColumn::DeltaNrme) +
           value(ReviewColumn::DeltaS) + joined(cause_keys(r.causes), ';') + "," +
           (r.corrected ? "1" : "0") + "\n";
  }
  return csv;
}

namespace {

// The row of a sample that did not load.
ReviewRow failed_row(int index, const std::string& problem) {
  ReviewRow row;
  row.index = index;
  row.done = true;
  row.problem = problem;
  return row;
}

}  // namespace

DatasetReview::DatasetReview(std::unique_ptr<SampleSource> source, std::string csv_path,
                             FailureCauseSettings cause_settings)
    : source_(std::move(source)),
      csv_path_(std::move(csv_path)),
      cause_settings_(cause_settings),
      policy_(source_->engine().policy),
      size_(source_->size()) {
  std::map<std::string, Flag> flags;
  if (std::ifstream(csv_path_)) flags = read_review_flags(csv_path_);
  rows_.resize(static_cast<size_t>(size_));
  for (int i = 0; i < size_; ++i) {
    ReviewRow& r = rows_[static_cast<size_t>(i)];
    r.index = i;
    r.id = source_->label(i);
    if (const auto f = flags.find(r.id); f != flags.end()) r.flagged = f->second.flagged, r.note = f->second.note;
  }
  worker_ = std::thread([this] { run(); });
}

DatasetReview::~DatasetReview() {
  stop_ = true;
  worker_.join();
}

void DatasetReview::run() {
  for (int i = 0; i < size_ && !stop_; ++i) {
    ReviewRow row;
    try {
      const Scene scene = source_->load(i);
      row = review_row(i, scene, baseline_fps(scene.sample), cause_settings_);
    } catch (const std::exception& e) {
      row = failed_row(i, e.what());
    }
    store(i, std::move(row));
    ++registered_;
  }
}

std::optional<Eigen::Matrix2Xf> DatasetReview::baseline_fps(const Sample& s) const {
  const LandmarkBaseline& baseline = source_->landmark_baseline();
  if (!baseline || !s.truth) return std::nullopt;
  return baseline(s);
}

void DatasetReview::store(int index, ReviewRow row) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ReviewRow& r = rows_.at(static_cast<size_t>(index));
  row.id = r.id;  // the label flags are kept by
  row.flagged = r.flagged;
  row.note = r.note;
  r = std::move(row);
}

void DatasetReview::update(int index, const Scene& scene) {
  store(index, review_row(index, scene, baseline_fps(scene.sample), cause_settings_));
  save();  // the CSV says at once that the sample was corrected
}

void DatasetReview::wait() const {
  while (!finished() && !stop_) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

std::vector<ReviewRow> DatasetReview::rows() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return rows_;
}

void DatasetReview::set_flag(int index, bool flagged) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    rows_.at(static_cast<size_t>(index)).flagged = flagged;
  }
  save();
}

void DatasetReview::set_note(int index, const std::string& note) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    rows_.at(static_cast<size_t>(index)).note = note;
  }
  save();
}

void DatasetReview::save() const {
  write_file_atomically(csv_path_, [&](std::ostream& out) { out << review_csv(rows()); });
}

}  // namespace shr::ui
