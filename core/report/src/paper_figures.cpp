#include "shr/report/paper_figures.h"

#include "shr/evaluation/summary.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "shr/evaluation/metrics.h"
#include "shr/evaluation/statistics.h"

namespace shr {

namespace {

using Value = std::function<std::optional<float>(const ResultRow&)>;

std::string level_label(int percent) { return std::to_string(percent) + " %"; }

std::string fixed(float v, int decimals = 4) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

// A box's cell: "median (q1–q3)"; "–" without values.
std::string box_cell(const std::vector<float>& values) {
  if (values.empty()) return "–";
  const BoxStatistics b = box_statistics(values);
  return fixed(b.median) + " (" + fixed(b.q1) + "–" + fixed(b.q3) + ")";
}

template <class Row>
std::vector<int> levels_of(const std::vector<Row>& rows) {
  std::set<int> levels;
  for (const Row& r : rows) levels.insert(occlusion_percent(r.occlusion));
  return {levels.begin(), levels.end()};
}

// Boxes by level, one series a getter, and the table of their medians (rows: series;
// columns: levels, then all levels together).
struct BoxData {
  std::vector<std::string> series;
  std::vector<std::function<std::optional<float>(size_t)>> value;  // of row i, per series
};

template <class Row>
std::pair<BoxPlotFigure, MarkdownTable> boxes(const std::vector<Row>& rows, const BoxData& d,
                                              const std::string& title, const std::string& y_label) {
  BoxPlotFigure f{title, "occluded share of the face", y_label, {}, d.series, {}, {}};
  const std::vector<int> levels = levels_of(rows);
  MarkdownTable t{{"method"}, {}};
  for (int l : levels) f.groups.push_back(level_label(l));
  f.values.assign(levels.size(), std::vector<std::vector<float>>(d.series.size()));
  std::vector<std::vector<float>> all(d.series.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const size_t g = std::lower_bound(levels.begin(), levels.end(), occlusion_percent(rows[i].occlusion)) - levels.begin();
    for (size_t k = 0; k < d.series.size(); ++k)
      if (const auto v = d.value[k](i)) f.values[g][k].push_back(*v), all[k].push_back(*v);
  }
  for (size_t g = 0; g < levels.size(); ++g) {
    size_t n = 0;
    for (const auto& v : f.values[g]) n = std::max(n, v.size());
    t.header.push_back(f.groups[g] + " (" + std::to_string(n) + ")");
  }
  t.header.push_back("all");
  for (size_t k = 0; k < d.series.size(); ++k) {
    if (all[k].empty()) continue;
    std::vector<std::string> line{d.series[k]};
    for (size_t g = 0; g < levels.size(); ++g) line.push_back(box_cell(f.values[g][k]));
    line.push_back(box_cell(all[k]));
    t.rows.push_back(line);
  }
  return {f, t};
}

// Each sample's rows by method. A sample's rows are consecutive and begin with FP(All)
// (results.h), so the same photo at several occlusion levels stays several samples.
using SampleRows = std::map<std::string, const ResultRow*>;

std::vector<SampleRows> samples_of(const std::vector<ResultRow>& rows) {
  std::vector<SampleRows> samples;
  for (const ResultRow& r : rows) {
    if (r.method == kFpAllMethod || samples.empty()) samples.emplace_back();
    samples.back()[r.method] = &r;
  }
  return samples;
}

std::vector<ResultRow> only(const std::vector<ResultRow>& rows, const std::vector<std::string>& methods) {
  std::vector<ResultRow> out;
  for (const ResultRow& r : rows)
    if (std::find(methods.begin(), methods.end(), r.method) != methods.end()) out.push_back(r);
  return out;
}

// Each method's value of a field for the samples that have the `anchor` method's row.
struct PerSample {
  std::shared_ptr<std::vector<SampleRows>> samples = std::make_shared<std::vector<SampleRows>>();
  std::vector<ResultRow> anchors;  // the anchor method's row of each (its id and occlusion)
  BoxData data;
};

PerSample per_sample(const std::vector<ResultRow>& rows, const std::string& anchor,
                     const std::vector<std::string>& methods, std::optional<float> ResultRow::*field) {
  PerSample p;
  for (SampleRows& s : samples_of(rows)) {
    const auto at = s.find(anchor);
    if (at == s.end() || !(at->second->*field)) continue;
    p.anchors.push_back(*at->second);
    p.samples->push_back(std::move(s));
  }
  for (const std::string& m : methods) {
    p.data.series.push_back(m);
    p.data.value.push_back([samples = p.samples, m, field](size_t i) -> std::optional<float> {
      const auto at = (*samples)[i].find(m);
      return at == (*samples)[i].end() ? std::nullopt : at->second->*field;
    });
  }
  return p;
}

}  // namespace

bool has_content(const ReportSection& section) { return !section.table.rows.empty(); }

ReportSection fig5_section(const std::vector<SpInitialisationRow>& rows) {
  ReportSection s{"fig5-sp-initialisation", "Fig. 5: SensiblePoints initialisation error", "", "", {}, {}};
  s.description =
      "The NME of the N SPs where they start, against the true FPs they stand for (over ω), by "
      "the occluded share of the face: robust shape retrieval (the median of the 5 nearest "
      "reference shapes aligned to the visible FPs), reprojection (the pose of the visible FPs), "
      "SHR's rule (reprojection up to 30° of yaw, retrieval beyond: where the refinement "
      "starts) and FP-net's own prediction. Boxes: quartiles, whiskers at 1.5 IQR; table: median "
      "(q1–q3), samples per level in brackets.";
  s.csv = "id,occlusion,retrieval,reprojection,rule,fp_net\n";
  for (const SpInitialisationRow& r : rows) {
    const SpInitialisationErrors& e = r.errors;
    s.csv += csv_quoted(r.id) + "," + csv_number(r.occlusion) + "," + csv_number(e.retrieval) + "," +
             csv_number(e.reprojection) + "," + csv_number(e.rule) + "," + csv_number(e.fp_net) + "\n";
  }
  if (rows.empty()) return s;
  BoxData d;
  const bool retrieval = std::any_of(rows.begin(), rows.end(), [](const auto& r) { return r.errors.retrieval; });
  if (retrieval) {
    d.series.push_back("retrieval");
    d.value.push_back([&rows](size_t i) { return rows[i].errors.retrieval; });
  }
  d.series.insert(d.series.end(), {"reprojection", "SHR's rule", "FP-net"});
  d.value.push_back([&rows](size_t i) { return std::optional<float>(rows[i].errors.reprojection); });
  d.value.push_back([&rows](size_t i) { return std::optional<float>(rows[i].errors.rule); });
  d.value.push_back([&rows](size_t i) { return std::optional<float>(rows[i].errors.fp_net); });
  auto [figure, table] = boxes(rows, d, "SensiblePoints initialisation error", "NME of the SPs (over ω)");
  s.plots.push_back({"", figure});
  s.table = table;
  if (!retrieval) s.description += " No reference database was given, so there is no retrieval.";
  return s;
}

ReportSection fig6_section(const std::vector<ResultRow>& rows, const std::vector<std::string>& policies) {
  ReportSection s{"fig6-alignment-score", "Fig. 6: alignment score under different policies", "", "", {}, {}};
  s.description =
      "The alignment score s (Eq. 1) of FP(Vis) and of FP(Vis)+SHR with each policy: per sample "
      "of the least occluded level, sorted by FP(Vis)'s score (the paper's lines, drawn without "
      "synthetic occlusion), and by occluded share (boxes: quartiles, "
      "whiskers at 1.5 IQR; table: median (q1–q3)). Greedy takes the best-scoring of the four "
      "moves; the networks act on the state alone; random picks uniformly.";
  std::vector<std::string> methods{kFpVisMethod};
  for (const std::string& p : policies) methods.push_back(shr_method(p));
  std::vector<std::string> written = methods;  // FP(All) begins each sample's rows
  written.insert(written.begin(), kFpAllMethod);
  s.csv = results_csv(only(rows, written));
  const PerSample p = per_sample(rows, kFpVisMethod, methods, &ResultRow::s);
  if (p.anchors.empty()) return s;
  auto [box, table] = boxes(p.anchors, p.data, "Alignment score by occlusion", "alignment score s");
  // Per sample of the least occluded level (the paper's Fig. 6: no synthetic occlusion), in
  // FP(Vis)'s order of score.
  int least = occlusion_percent(p.anchors.front().occlusion);
  for (const ResultRow& a : p.anchors) least = std::min(least, occlusion_percent(a.occlusion));
  std::vector<size_t> order;
  for (size_t i = 0; i < p.anchors.size(); ++i)
    if (occlusion_percent(p.anchors[i].occlusion) == least) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return *p.anchors[a].s < *p.anchors[b].s; });
  LinePlotFigure lines{"Alignment score per sample, " + level_label(least) + " occluded",
                       "sample (by FP(Vis)'s score)", "alignment score s", {}, {}, false};
  for (size_t k = 0; k < methods.size(); ++k) {
    LineSeries series{methods[k], {}, {}};
    for (size_t rank = 0; rank < order.size(); ++rank)
      if (const auto v = p.data.value[k](order[rank])) series.x.push_back(static_cast<float>(rank + 1)), series.y.push_back(*v);
    if (!series.y.empty()) lines.series.push_back(series);
  }
  s.plots = {{"per-sample", lines}, {"distribution", box}};
  s.table = table;
  return s;
}

ReportSection fig7_section(const std::vector<ResultRow>& rows, const std::string& policy) {
  ReportSection s{"fig7-nrme", "Fig. 7: model registration error (NRME)", "", "", {}, {}};
  s.description =
      "NRME (the 38 projected landmarks against the truth, over ω) of FP(All), FP(Vis) and "
      "FP(Vis)+SHR (" + policy + " policy) by occluded share, on the samples whose truth has a "
      "pose (synthetic faces, or photos reconstructed by `shr reconstruct`). Boxes: quartiles, "
      "whiskers at 1.5 IQR; table: median (q1–q3), samples per level in brackets.";
  const std::vector<std::string> methods{kFpAllMethod, kFpVisMethod, shr_method(policy)};
  std::vector<ResultRow> used;
  for (const ResultRow& r : only(rows, methods))
    if (r.nrme) used.push_back(r);
  s.csv = results_csv(used);
  const PerSample p = per_sample(rows, kFpAllMethod, methods, &ResultRow::nrme);
  if (p.anchors.empty()) return s;
  auto [box, table] = boxes(p.anchors, p.data, "Model registration error", "NRME (over ω)");
  s.plots.push_back({"", box});
  s.table = table;
  return s;
}

namespace {

struct LandmarkFigures {
  double nme = 0, occluded = 0;
  int faces = 0, occluded_fps = 0, failures = 0;
  int not_found = 0;  // faces the method's face detector missed
  void add(const ResultRow& r) {
    nme += r.nme.value_or(0), ++faces;
    if (r.occluded_nme) occluded += *r.occluded_nme * r.occluded_fps, occluded_fps += r.occluded_fps;
    failures += r.failure.value_or(false);
  }
  float nme_percent() const { return static_cast<float>(100 * nme / faces); }
  std::optional<float> occluded_percent() const {
    if (!occluded_fps) return std::nullopt;
    return static_cast<float>(100 * occluded / occluded_fps);
  }
  float failure_percent() const { return 100.0f * failures / faces; }
  // Over all faces, a face not found being a failure.
  float all_faces_failure_percent() const {
    return 100 * failures_over_all_faces(faces ? failures / static_cast<float>(faces) : 0, faces, not_found);
  }
  // NME / occluded FPs' NME / failures of the faces found; where some were not found, how
  // many were, and the failures over all faces (a face not found being one).
  std::string cell() const {
    if (!faces && !not_found) return "–";
    std::string c = "–";
    if (faces) {
      const auto o = occluded_percent();
      c = fixed(nme_percent(), 2) + " / " + (o ? fixed(*o, 2) : "–") + " / " + fixed(failure_percent(), 1);
    }
    if (not_found)
      c += " (" + std::to_string(faces) + " of " + std::to_string(faces + not_found) + " found; all faces: " +
           fixed(all_faces_failure_percent(), 1) +
           ")";
    return c;
  }
};

}  // namespace

ReportSection table2_section(const std::vector<ResultRow>& rows, const std::string& policy,
                             const NotFound& not_found) {
  ReportSection s{"table2-landmarks", "Table 2: NME of the 19 FPs", "", "", {}, {}};
  s.description =
      "The 19 FPs' NME (over √(w·h) of the true landmark box), the mean error of the FPs the "
      "truth says are occluded, and the failure rate (a face's NME above 4 %), all in %, of "
      "FP-net, FP-net+SHR (" + policy + " policy: FP-net's detections where an FP is judged visible, "
      "the registered model's projection where occluded) and dlib's 68-point predictor where it "
      "ran (on its own HOG detector's box, and on the networks' face detector's box moved into "
      "dlib's box convention: the two predictors on the same faces), by occluded share. Cells: NME / occluded FPs' NME / failures of the faces the method "
      "found; where its face detector missed some, how many it found and its failures over all "
      "faces, a face not found being one. The paper's values are "
      "on COFW (real occlusion, ω the bounding box size), drawn as reference lines.";
  std::vector<std::string> methods{kFpNetMethod, fp_net_shr_method(policy), kDlibMethod, kDlibOnDetectorMethod};
  const std::vector<ResultRow> used = only(rows, methods);
  s.csv = results_csv(used);
  if (used.empty()) return s;
  const std::vector<int> levels = levels_of(used);
  std::map<std::string, std::map<int, LandmarkFigures>> by;
  std::map<std::string, LandmarkFigures> all;
  for (const ResultRow& r : used) by[r.method][occlusion_percent(r.occlusion)].add(r), all[r.method].add(r);
  for (const auto& [method, levels_missed] : not_found)
    for (const auto& [level, n] : levels_missed) by[method][level].not_found += n, all[method].not_found += n;
  s.table.header = {"method"};
  for (int l : levels) s.table.header.push_back(level_label(l));
  s.table.header.push_back("all");
  LinePlotFigure nme{"NME of the 19 FPs", "occluded share of the face (%)", "NME (%)", {}, {}, true};
  LinePlotFigure occluded{"NME of the occluded FPs", "occluded share of the face (%)", "NME of occluded FPs (%)", {}, {}, true};
  LinePlotFigure failures{"Failures (NME > 4 % or not found)", "occluded share of the face (%)",
                          "failures (%)", {}, {}, true};
  for (const std::string& m : methods) {
    if (!by.count(m)) continue;
    std::vector<std::string> line{m};
    LineSeries a{m, {}, {}}, o{m, {}, {}}, f{m, {}, {}};
    for (int l : levels) {
      const LandmarkFigures& x = by[m][l];
      line.push_back(x.cell());
      if (x.faces || x.not_found) f.x.push_back(static_cast<float>(l)), f.y.push_back(x.all_faces_failure_percent());
      if (!x.faces) continue;
      a.x.push_back(static_cast<float>(l)), a.y.push_back(x.nme_percent());
      if (const auto v = x.occluded_percent()) o.x.push_back(static_cast<float>(l)), o.y.push_back(*v);
    }
    line.push_back(all[m].cell());
    s.table.rows.push_back(line);
    nme.series.push_back(a), failures.series.push_back(f);
    if (!o.y.empty()) occluded.series.push_back(o);
  }
  for (const PaperTable2Row& p : kPaperTable2) {
    std::vector<std::string> line(s.table.header.size(), "");
    line.front() = std::string("paper: ") + p.method + " (COFW)";
    line.back() = fixed(p.nme, 2) + " / " + fixed(p.occluded_nme, 2) + " / " + fixed(p.failures, 2);
    s.table.rows.push_back(line);
    if (std::string(p.method) == "RCPR") continue;  // off the scale of the others' failures
    const std::string label = std::string("paper: ") + p.method;
    nme.references.push_back({label, p.nme});
    occluded.references.push_back({label, p.occluded_nme});
    failures.references.push_back({label, p.failures});
  }
  s.plots = {{"nme", nme}, {"occluded", occluded}, {"failures", failures}};
  if (occluded.series.empty()) s.plots.erase(s.plots.begin() + 1);
  return s;
}

ReportSection learning_curve_section(const CsvTable& log, const std::string& name) {
  const int epoch = log.column("epoch");
  if (epoch < 0) throw std::runtime_error(name + ": a training log needs an 'epoch' column");
  std::string key = "learning-curve-";  // a file name: letters, digits and hyphens
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c))) key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (key.back() != '-') key += '-';
  }
  while (key.back() == '-') key.pop_back();
  ReportSection s{key, "Learning curve: " + name, "", "", {}, {}};
  s.description =
      "Each epoch's figures from the training log (training.csv), training and validation on one "
      "plot; the time of each epoch is in the CSV, not in the table (it differs run to run).";
  const int seconds = log.column("seconds");
  const auto without_seconds = [seconds](std::vector<std::string> fields) {
    if (seconds >= 0) fields.erase(fields.begin() + seconds);
    return fields;
  };
  s.summary_table = false;
  s.table.header = without_seconds(log.header);
  for (const std::vector<std::string>& row : log.rows) s.table.rows.push_back(without_seconds(row));
  const auto csv_line = [](const std::vector<std::string>& fields) {
    std::string line;
    for (size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + csv_quoted(fields[i]);
    return line + "\n";
  };
  s.csv = csv_line(log.header);
  for (const auto& row : log.rows) s.csv += csv_line(row);
  const auto number = [&](const std::string& text, size_t row, size_t column) {
    char* end = nullptr;
    const float v = std::strtof(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size())
      throw std::runtime_error(name + ", line " + std::to_string(row + 2) + ": '" + text + "' in column '" +
                               log.header[column] + "' is not a number");
    return v;
  };
  // train_X and validation_X share plot X; any other column is a plot of its own.
  std::map<std::string, LinePlotFigure> plots;
  std::vector<std::string> order;
  for (size_t c = 0; c < log.header.size(); ++c) {
    const std::string& column = log.header[c];
    if (static_cast<int>(c) == epoch || column == "seconds") continue;
    std::string plot = column;
    for (const char* prefix : {"train_", "validation_"})
      if (plot.rfind(prefix, 0) == 0) plot = plot.substr(std::string(prefix).size());
    if (!plots.count(plot)) {
      order.push_back(plot);
      plots[plot] = {name + ": " + plot, "epoch", plot, {}, {}, true};
    }
    LineSeries series{column, {}, {}};
    for (size_t r = 0; r < log.rows.size(); ++r) {
      const float x = number(log.rows[r][static_cast<size_t>(epoch)], r, static_cast<size_t>(epoch));
      const float y = number(log.rows[r][c], r, c);
      if (!std::isnan(y)) series.x.push_back(x), series.y.push_back(y);
    }
    if (!series.y.empty()) plots[plot].series.push_back(series);
  }
  for (const std::string& p : order)
    if (!plots[p].series.empty()) s.plots.push_back({p, plots[p]});
  return s;
}

}  // namespace shr
