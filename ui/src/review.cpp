#include "shr/ui/review.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "shr/data/corrections.h"

namespace shr::ui {

ReviewRow review_row(int index, const Scene& scene) {
  ReviewRow row;
  row.index = index;
  row.id = scene.sample.id;
  row.done = true;
  row.corrected = !scene.entry.empty() && is_corrected(scene.entry);
  if (!scene.registration) {
    const bool maps = scene.sample.fp_maps && scene.sample.nfp_maps;
    row.problem = !maps ? "no maps: nothing to register" : scene.note.empty() ? "not registered" : scene.note;
    return row;
  }
  const Registration& r = *scene.registration;
  const Evaluation& e = r.figures;
  row.s_best = e.best.s;
  if (e.fp_vis.valid) row.s_fp_vis = e.fp_vis.s;
  row.nrme_best = e.best.nrme;
  row.nrme_fp_all = e.fp_all.nrme;
  row.nrme_fp_vis = e.fp_vis.nrme;
  row.visibility_errors = e.visibility_errors;
  return row;
}

const char* review_metric_name(ReviewMetric m) {
  switch (m) {
    case ReviewMetric::NrmeBest:
      return "NRME (SHR) above";
    case ReviewMetric::NrmeFpVis:
      return "NRME FP(Vis) above";
    case ReviewMetric::ScoreBest:
      return "s (SHR) below";
    case ReviewMetric::VisibilityErrors:
      return "visibility errors above";
  }
  return "?";
}

std::optional<float> metric_value(const ReviewRow& row, ReviewMetric m) {
  switch (m) {
    case ReviewMetric::NrmeBest:
      return row.nrme_best;
    case ReviewMetric::NrmeFpVis:
      return row.nrme_fp_vis;
    case ReviewMetric::ScoreBest:
      return row.s_best;
    case ReviewMetric::VisibilityErrors:
      if (row.visibility_errors) return static_cast<float>(*row.visibility_errors);
      return std::nullopt;
  }
  return std::nullopt;
}

bool is_failure(const ReviewRow& row, ReviewMetric m, float threshold) {
  const std::optional<float> v = metric_value(row, m);
  if (!v) return false;
  return m == ReviewMetric::ScoreBest ? *v < threshold : *v > threshold;
}

std::optional<int> next_failure(const std::vector<ReviewRow>& rows, int from, bool forward,
                                ReviewMetric m, float threshold) {
  const int n = static_cast<int>(rows.size());
  for (int i = forward ? from + 1 : from - 1; i >= 0 && i < n; i += forward ? 1 : -1) {
    if (is_failure(rows[static_cast<size_t>(i)], m, threshold)) return i;
  }
  return std::nullopt;
}

namespace {

// A column's sort key; nullopt for a row without it (sorted last).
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
      return metric_value(row, ReviewMetric::VisibilityErrors);
    case ReviewColumn::Flag:
      return row.flagged ? 1.0f : 0.0f;
  }
  return std::nullopt;
}

std::string quoted(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number(const std::optional<float>& v) {
  if (!v) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", *v);
  return text;
}

// The fields of one CSV line (RFC 4180 quoting); nullopt when a quote is left open.
std::optional<std::vector<std::string>> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool in_quotes = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  if (in_quotes) return std::nullopt;
  return fields;
}

constexpr const char* kCsvHeader =
    "id,flagged,note,s_shr,s_fp_vis,nrme_shr,nrme_fp_all,nrme_fp_vis,visibility_errors,corrected";

}  // namespace

std::vector<int> sorted_rows(const std::vector<ReviewRow>& rows, ReviewColumn column,
                             bool ascending) {
  std::vector<int> order(rows.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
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
    const std::optional<float> errors = metric_value(r, ReviewMetric::VisibilityErrors);
    csv += quoted(r.id) + "," + (r.flagged ? "1" : "0") + "," + quoted(r.note) + "," +
           number(r.s_best) + "," + number(r.s_fp_vis) + "," + number(r.nrme_best) + "," +
           number(r.nrme_fp_all) + "," + number(r.nrme_fp_vis) + "," + number(errors) + "," +
           (r.corrected ? "1" : "0") + "\n";
  }
  return csv;
}

std::map<std::string, Flag> parse_review_flags(const std::string& csv, const std::string& what) {
  std::istringstream in(csv);
  std::string line;
  if (!std::getline(in, line) || line.rfind("id,flagged,note", 0) != 0)
    throw std::runtime_error(what + ": not a review CSV (its header is not \"" + kCsvHeader + "\")");
  std::map<std::string, Flag> flags;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    const auto fields = csv_fields(line);
    if (!fields || fields->size() < 3 || ((*fields)[1] != "0" && (*fields)[1] != "1")) {
      throw std::runtime_error(what + ": line " + std::to_string(number) +
                               " is not id,flagged (0 or 1),note,...");
    }
    flags[(*fields)[0]] = {(*fields)[1] == "1", (*fields)[2]};
  }
  return flags;
}

DatasetReview::DatasetReview(std::unique_ptr<SampleSource> source, std::string csv_path)
    : source_(std::move(source)),
      csv_path_(std::move(csv_path)),
      policy_(source_->engine().policy),
      size_(source_->size()) {
  std::map<std::string, Flag> flags;
  if (std::ifstream in(csv_path_); in) {
    std::stringstream text;
    text << in.rdbuf();
    flags = parse_review_flags(text.str(), csv_path_);
  }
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
      row = review_row(i, source_->load(i));
    } catch (const std::exception& e) {
      row.index = i;
      row.done = true;
      row.problem = e.what();
    }
    store(i, std::move(row));
    ++registered_;
  }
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
  store(index, review_row(index, scene));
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
  std::ofstream out(csv_path_);
  if (!(out << review_csv(rows()))) throw std::runtime_error(csv_path_ + ": cannot write the review");
}

}  // namespace shr::ui
