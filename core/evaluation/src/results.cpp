#include "shr/evaluation/results.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "shr/common/csv.h"
#include "shr/evaluation/metrics.h"
#include "shr/evaluation/statistics.h"
#include "result_row_json.h"

namespace shr {

namespace {

using json = nlohmann::ordered_json;  // keys in the order written: id first, metadata as given

constexpr const char* kColumns[] = {"id", "occlusion", "method", "s", "s1", "s2", "s3", "nrme", "nme",
                                    "occluded_nme", "occluded_fps", "failure", "yaw", "pitch", "roll",
                                    "visibility_errors", "time_ms", "fallback"};

template <class T>
std::string integer(const std::optional<T>& v) {
  return v ? std::to_string(static_cast<int>(*v)) : "";
}

ResultRow new_row(const std::string& id, float occlusion, const std::string& method) {
  ResultRow r;
  r.id = id, r.occlusion = occlusion, r.method = method;
  return r;
}

ResultRow hypothesis_row(const Sample& s, const Evaluation& e, const std::string& method,
                         const ScoredPose& p, const HypothesisFigures& f) {
  ResultRow r = new_row(s.id, e.occlusion, method);
  r.s = p.score.s, r.s1 = p.score.s1, r.s2 = p.score.s2, r.s3 = p.score.s3;
  r.nrme = f.nrme, r.nme = f.nme;
  r.fallback = f.fallback;
  if (p.valid) {
    const Eigen::Vector3f a = p.pose.angles();
    r.yaw = a[0], r.pitch = a[1], r.roll = a[2];
  }
  return r;
}

}  // namespace

std::string shr_method(const std::string& policy) { return "FP(Vis)+SHR " + policy; }
std::string fp_net_shr_method(const std::string& policy) { return "FP-net+SHR " + policy; }

int occlusion_percent(float occlusion) { return static_cast<int>(std::lround(100 * occlusion)); }

ResultRow landmark_row(const std::string& id, float occlusion, const std::string& method,
                       const Eigen::VectorXf& errors, const std::array<bool, kNumFPs>& occluded) {
  if (errors.size() != kNumFPs)
    throw std::invalid_argument(method + " of " + id + ": " + std::to_string(errors.size()) + " FP errors, not 19");
  ResultRow r = new_row(id, occlusion, method);
  r.nme = errors.mean();
  r.failure = landmark_failure(*r.nme);
  double sum = 0;
  for (int k = 0; k < kNumFPs; ++k)
    if (occluded[k]) sum += errors[k], ++r.occluded_fps;
  if (r.occluded_fps) r.occluded_nme = static_cast<float>(sum / r.occluded_fps);
  return r;
}

std::vector<ResultRow> result_rows(const Sample& s, const Trace& t, const Evaluation& e,
                                   const std::string& policy, bool with_baselines,
                                   std::optional<float> time_ms) {
  std::vector<ResultRow> rows;
  if (with_baselines) {
    rows.push_back(hypothesis_row(s, e, kFpAllMethod, t.fp_all, e.fp_all));
    rows.push_back(hypothesis_row(s, e, kFpVisMethod, t.fp_vis, e.fp_vis));
    rows.back().visibility_errors = e.visibility_errors;
  }
  rows.push_back(hypothesis_row(s, e, shr_method(policy), t.best, e.best));
  rows.back().visibility_errors = e.visibility_errors;
  rows.back().time_ms = time_ms;
  if (e.fp_net_errors.size()) {
    if (with_baselines) rows.push_back(landmark_row(s.id, e.occlusion, kFpNetMethod, e.fp_net_errors, e.occluded));
    rows.push_back(landmark_row(s.id, e.occlusion, fp_net_shr_method(policy), e.shr_errors, e.occluded));
  }
  return rows;
}

std::string results_csv(const std::vector<ResultRow>& rows) {
  std::string csv;
  for (const char* c : kColumns) csv += std::string(csv.empty() ? "" : ",") + c;
  csv += "\n";
  for (const ResultRow& r : rows) {
    const std::vector<std::string> fields{
        csv_quoted(r.id), csv_number(r.occlusion), csv_quoted(r.method), csv_number(r.s), csv_number(r.s1),
        csv_number(r.s2), csv_number(r.s3), csv_number(r.nrme), csv_number(r.nme), csv_number(r.occluded_nme),
        std::to_string(r.occluded_fps), integer(r.failure), csv_number(r.yaw), csv_number(r.pitch),
        csv_number(r.roll), integer(r.visibility_errors), csv_number(r.time_ms), r.fallback ? "1" : "0"};
    for (size_t i = 0; i < fields.size(); ++i) csv += (i ? "," : "") + fields[i];
    csv += "\n";
  }
  return csv;
}

std::vector<ResultRow> parse_results_csv(const std::string& text, const std::string& what) {
  const CsvTable table = parse_csv(text, what);
  std::vector<int> at;
  for (const char* c : kColumns) {
    at.push_back(table.column(c));
    if (at.back() < 0) throw std::runtime_error(what + ": no column '" + c + "'");
  }
  std::vector<ResultRow> rows;
  for (size_t line = 0; line < table.rows.size(); ++line) {
    const std::vector<std::string>& f = table.rows[line];
    const auto field = [&](int c) -> const std::string& { return f[static_cast<size_t>(at[static_cast<size_t>(c)])]; };
    const auto value = [&](int c) -> std::optional<float> {
      const std::string& v = field(c);
      if (v.empty()) return std::nullopt;
      char* end = nullptr;
      const float x = std::strtof(v.c_str(), &end);
      if (end != v.c_str() + v.size())
        throw std::runtime_error(what + ", line " + std::to_string(line + 2) + ": '" + v + "' in column '" +
                                 kColumns[c] + "' is not a number");
      return x;
    };
    ResultRow r = new_row(field(0), value(1).value_or(0), field(2));
    r.s = value(3), r.s1 = value(4), r.s2 = value(5), r.s3 = value(6);
    r.nrme = value(7), r.nme = value(8), r.occluded_nme = value(9);
    r.occluded_fps = static_cast<int>(value(10).value_or(0));
    if (const auto v = value(11)) r.failure = *v != 0;
    r.yaw = value(12), r.pitch = value(13), r.roll = value(14);
    if (const auto v = value(15)) r.visibility_errors = static_cast<int>(*v);
    r.time_ms = value(16);
    r.fallback = value(17).value_or(0) != 0;
    rows.push_back(std::move(r));
  }
  return rows;
}

namespace {

// Six significant digits, as the CSV writes them (a float's own digits would print as 17).
json real(double v) { return std::stod(csv_number(static_cast<float>(v))); }

json box_json(const std::vector<float>& values) {
  if (values.empty()) return nullptr;
  json box = json::object();
  for (const auto& [name, value] : box_fields(box_statistics(values))) box[name] = real(value);
  return box;
}

// The summary of one method's rows at one level (or all).
json group_json(const std::string& method, const std::string& level, const std::vector<const ResultRow*>& rows) {
  std::vector<float> s, nrme, nme;
  double occluded = 0;
  int occluded_fps = 0, failures = 0, judged = 0;
  for (const ResultRow* r : rows) {
    if (r->s) s.push_back(*r->s);
    if (r->nrme) nrme.push_back(*r->nrme);
    if (r->nme) nme.push_back(*r->nme);
    if (r->occluded_nme) occluded += *r->occluded_nme * r->occluded_fps, occluded_fps += r->occluded_fps;
    if (r->failure) failures += *r->failure, ++judged;
  }
  return {{"method", method},
          {"occlusion", level},
          {"count", rows.size()},
          {"s", box_json(s)},
          {"nrme", box_json(nrme)},
          {"nme", box_json(nme)},
          {"occluded_nme", occluded_fps ? real(occluded / occluded_fps) : json(nullptr)},
          {"occluded_fps", occluded_fps},
          {"failure_rate", judged ? real(static_cast<double>(failures) / judged) : json(nullptr)}};
}

}  // namespace

json result_row_json(const ResultRow& r, RowNumbers numbers) {
  const auto number = [numbers](const std::optional<float>& v) {
    return !v ? json(nullptr) : numbers == RowNumbers::Exact ? json(*v) : real(*v);
  };
  return {{"id", r.id},
          {"occlusion", number(r.occlusion)},
          {"method", r.method},
          {"s", number(r.s)},
          {"s1", number(r.s1)},
          {"s2", number(r.s2)},
          {"s3", number(r.s3)},
          {"nrme", number(r.nrme)},
          {"nme", number(r.nme)},
          {"occluded_nme", number(r.occluded_nme)},
          {"occluded_fps", r.occluded_fps},
          {"failure", r.failure ? json(*r.failure) : json(nullptr)},
          {"yaw", number(r.yaw)},
          {"pitch", number(r.pitch)},
          {"roll", number(r.roll)},
          {"visibility_errors", r.visibility_errors ? json(*r.visibility_errors) : json(nullptr)},
          {"time_ms", number(r.time_ms)},
          {"fallback", r.fallback}};
}

std::string results_json(const std::vector<ResultRow>& rows, const Metadata& metadata) {
  json meta = json::object();
  for (const auto& [key, value] : metadata) meta[key] = value;
  // Methods in their first row's order, levels ascending, then all levels.
  std::vector<std::string> methods;
  std::map<std::string, std::map<int, std::vector<const ResultRow*>>> groups;
  for (const ResultRow& r : rows) {
    if (!groups.count(r.method)) methods.push_back(r.method);
    groups[r.method][occlusion_percent(r.occlusion)].push_back(&r);
  }
  json summary = json::array();
  for (const std::string& m : methods) {
    std::vector<const ResultRow*> all;
    for (const auto& [level, group] : groups[m]) {
      summary.push_back(group_json(m, std::to_string(level) + " %", group));
      all.insert(all.end(), group.begin(), group.end());
    }
    summary.push_back(group_json(m, "all", all));
  }
  json list = json::array();
  for (const ResultRow& r : rows) list.push_back(result_row_json(r, RowNumbers::SixDigits));
  return json{{"format", "shr-results"}, {"version", 1}, {"metadata", meta}, {"summary", summary}, {"rows", list}}
      .dump(1);
}

}  // namespace shr
