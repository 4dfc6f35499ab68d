// shr report DATASET... --out DIR: the experiments of the paper's Section 5 on the given data
// (Fig. 5, 6, 7, Table 2, learning curves; paper_figures.h), each written as a CSV of
// per-sample values, a JSON summary, plots (PNG and SVG) and Markdown, with DIR/index.md
// linking them and the registration's rows as results.csv and results.json.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "batch_errors.h"
#include "commands.h"
#include "detector_input.h"
#include "progress.h"
#include "readme_section.h"
#include "registration_runs.h"
#include "registration_options.h"
#include "result_files.h"
#include "run_metadata.h"
#include "shr/baselines/dlib_baseline.h"
#include "shr/common/atomic_file.h"
#include "shr/common/parallel.h"
#include "shr/report/paper_figures.h"

namespace shr::app {

namespace {

namespace fs = std::filesystem;

struct ReportOptions {
  std::vector<std::string> inputs, training;
  std::vector<std::string> figures{"fig5", "fig6", "fig7", "table2"};
  std::string out, title = "SHR report";
  ReadmeSection readme;
  RegistrationOptions registration;
  DetectorOptions detectors;
  SplitOptions split;
  bool dlib = false, quiet = false;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
};

// What one sample gives the report.
struct SampleResults {
  std::vector<ResultRow> rows;
  std::optional<SpInitialisationRow> sp;
  bool dlib_missed = false;
  std::optional<float> not_found;  // the face detector found no face: its occluded share
  bool oracle_crop = false;        // the maps were made around the true landmarks
};

SampleResults register_for_report(const ReportOptions& o, const RegistrationSetup& setup,
                                  const Sample& s, const DlibShapePredictor* dlib) {
  const RegistrationModel model = setup.model_for(s);
  const std::vector<PolicyKind> kinds = o.registration.policy_kinds();
  SampleResults out;
  out.oracle_crop = box_from(s) == "truth";
  for (size_t k = 0; k < kinds.size(); ++k) {
    const auto [t, ms] = timed_registration(setup, s, model, kinds[k]);
    const Evaluation e = evaluate(s, model, t);
    for (ResultRow& r : result_rows(s, t, e, o.registration.policies[k], k == 0, ms)) out.rows.push_back(std::move(r));
    if (k > 0 || !s.truth) continue;
    out.sp = {s.id, e.occlusion,
              sp_initialisation_errors(setup.input_for(s, model), t, setup.settings().params)};
    if (dlib) {
      const DlibErrors d = dlib_errors(s, *dlib, o.detectors.crop == "truth");
      if (d.missed) out.dlib_missed = true;
      else out.rows.push_back(landmark_row(s.id, e.occlusion, kDlibMethod, d.errors, e.occluded));
      if (const Eigen::VectorXf on = dlib_on_detector_errors(s, *dlib); on.size())
        out.rows.push_back(landmark_row(s.id, e.occlusion, kDlibOnDetectorMethod, on, e.occluded));
    }
  }
  return out;
}

// Every entry registered, in the entries' order; an entry that fails is named and skipped.
std::vector<SampleResults> register_all(const ReportOptions& o, const std::vector<std::string>& entries) {
  const RegistrationSetup setup = o.registration.setup();
  DetectorContext detectors(o.detectors);
  std::unique_ptr<DlibShapePredictor> dlib;
  if (o.dlib) dlib = std::make_unique<DlibShapePredictor>();
  std::vector<std::optional<SampleResults>> results(entries.size());
  BatchErrors errors;
  Progress progress("report", static_cast<int>(entries.size()));
  parallel_for(static_cast<int>(entries.size()), o.threads, [&](int i) {
    errors.attempt(entries[i], [&] {
      try {
        results[static_cast<size_t>(i)] = register_for_report(o, setup, detectors.read(entries[i]), dlib.get());
      } catch (const NoFaceFound& e) {
        if (!e.occlusion) throw;
        results[static_cast<size_t>(i)] = SampleResults{{}, std::nullopt, false, e.occlusion};
      }
    });
    progress.advance();
  });
  progress.finish();
  std::vector<SampleResults> done;
  for (auto& r : results)
    if (r) done.push_back(std::move(*r));
  if (done.empty()) throw std::runtime_error("no sample could be registered");
  if (errors.count())
    std::fprintf(stderr, "%d of %zu samples could not be registered and are left out\n", errors.count(), entries.size());
  return done;
}

// "NAME=FILE"; FILE alone is named by its folder when it is a training.csv ("policy" for
// policy/training.csv), else by its name less ".training.csv" ("fp_net" for fp_net.training.csv).
std::pair<std::string, std::string> training_log(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq != std::string::npos && eq > 0) return {text.substr(0, eq), text.substr(eq + 1)};
  const fs::path p(text);
  const std::string folder = fs::absolute(p).parent_path().filename().string();
  if (p.filename() == "training.csv" && !folder.empty()) return {folder, text};
  std::string name = p.filename().string();
  for (const std::string suffix : {".csv", ".training"}) {
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      name.resize(name.size() - suffix.size());
  }
  return {name, text};
}

using TrainingLogs = std::vector<std::pair<std::string, CsvTable>>;

std::vector<ReportSection> sections(const ReportOptions& o, const std::vector<SampleResults>& results,
                                    const TrainingLogs& training) {
  const std::string& main_policy = o.registration.policies.front();
  std::vector<ResultRow> rows;
  std::vector<SpInitialisationRow> sp;
  NotFound not_found;
  int oracle_crops = 0;
  for (const SampleResults& r : results) {
    oracle_crops += r.oracle_crop;
    rows.insert(rows.end(), r.rows.begin(), r.rows.end());
    if (r.sp) sp.push_back(*r.sp);
    if (r.not_found)
      for (const std::string& m : {std::string(kFpNetMethod), fp_net_shr_method(main_policy)})
        ++not_found[m][occlusion_percent(*r.not_found)];
    if (r.dlib_missed) ++not_found[kDlibMethod][occlusion_percent(r.sp->occlusion)];
  }
  const auto asked = [&](const char* figure) {
    return std::find(o.figures.begin(), o.figures.end(), figure) != o.figures.end();
  };
  std::vector<ReportSection> all;
  if (asked("fig5")) all.push_back(fig5_section(sp));
  if (asked("fig6")) all.push_back(fig6_section(rows, o.registration.policies));
  if (asked("fig7")) all.push_back(fig7_section(rows, main_policy));
  if (asked("table2")) {
    all.push_back(table2_section(rows, main_policy, not_found));
    if (oracle_crops)
      all.back().description = "ORACLE: the maps of " + std::to_string(oracle_crops) +
                               " faces were made around their TRUE LANDMARKS (--crop truth), which no user has. " +
                               all.back().description;
  }
  for (const auto& [name, log] : training) all.push_back(learning_curve_section(log, name));
  std::vector<ReportSection> kept;
  for (ReportSection& s : all) {
    if (has_content(s)) kept.push_back(std::move(s));
    else if (!o.quiet) std::printf("%s: nothing to show in these results (left out)\n", s.title.c_str());
  }
  return kept;
}

// The README's section: the report's sections, their plots linked from the README's folder.
void update_readme(const ReportOptions& o, const std::vector<ReportSection>& sections) {
  const fs::path readme = fs::absolute(o.readme.path);
  const std::string images = fs::relative(fs::absolute(o.out), readme.parent_path()).generic_string();
  std::string content;
  for (const ReportSection& s : sections) content += "\n" + section_markdown(s, {images, "###", true});
  rewrite_readme_section(o.readme, content, o.quiet);
}

void report(const ReportOptions& o) {
  const std::vector<std::string> entries = entries_in_split(o.inputs, o.split);
  if (entries.empty()) throw std::runtime_error("no samples in the given data");
  TrainingLogs training;  // read first: a missing log is no reason to register everything
  for (const std::string& t : o.training) {
    const auto [name, path] = training_log(t);
    training.emplace_back(name, read_csv_file(path));
  }
  fs::create_directories(o.out);
  const std::vector<SampleResults> results = register_all(o, entries);
  const Metadata metadata = run_metadata(o.registration, o.inputs);
  const std::vector<ReportSection> kept = sections(o, results, training);
  for (const ReportSection& s : kept) write_section(s, metadata, o.out);
  std::vector<ResultRow> rows;
  for (const SampleResults& r : results) rows.insert(rows.end(), r.rows.begin(), r.rows.end());
  const fs::path out(o.out);
  write_result_files({(out / "results.csv").string(), (out / "results.json").string(), true}, rows, metadata);
  write_file_atomically((out / "index.md").string(),
                        [&](std::ostream& f) { f << index_markdown(o.title, kept, metadata); });
  if (!o.quiet)
    std::printf("wrote %s (%zu section%s, %zu samples)\n", (out / "index.md").c_str(), kept.size(),
                kept.size() == 1 ? "" : "s", results.size());
  if (o.readme.asked()) update_readme(o, kept);
}

}  // namespace

void add_report_command(CLI::App& cli) {
  auto o = std::make_shared<ReportOptions>();
  o->registration.policies = policy_kind_names();
  CLI::App* c = cli.add_subcommand(
      "report",
      "Run the experiments of the paper's Section 5 on the given data and write, for each of "
      "Fig. 5 (SP initialisation error), Fig. 6 (alignment score by policy), Fig. 7 (NRME of "
      "FP(All), FP(Vis), FP(Vis)+SHR), Table 2 (the 19 FPs' NME, occluded FPs, failures) and the "
      "learning curves of --training logs: a CSV of per-sample values, a JSON of the plotted "
      "values, plots (PNG, SVG) and Markdown; OUT/index.md links them and records the version, "
      "data and settings");
  c->add_option("DATASET", o->inputs, "Dataset folders or samples (entries without maps get the networks')")
      ->required();
  c->add_option("--out", o->out, "Folder for the report")->required();
  c->add_option("--title", o->title, "The report's title")->capture_default_str();
  c->add_option("--figures", o->figures,
                "Which of the paper's figures to make (a protocol may differ by figure: the paper's "
                "Fig. 6 and 7 register reconstructed models, its Table 2 a generic one)")
      ->check(CLI::IsMember({"fig5", "fig6", "fig7", "table2"}))
      ->capture_default_str();
  c->add_option("--training", o->training,
                "Training logs to draw as learning curves (train-policy's or train-detector's "
                "training.csv), as NAME=FILE, or FILE (named by its folder when it is a training.csv, else by "
                "its file name)");
  c->add_flag("--dlib", o->dlib,
              "Also run dlib's 68-point predictor for Table 2, on its own HOG face detector's box "
              "(as shr register --dlib)");
  add_readme_section_options(*c, o->readme);
  c->add_flag("--quiet", o->quiet, "Print nothing but errors")->each([](const std::string&) { set_progress_quiet(true); });
  add_detector_options(*c, o->detectors);
  add_split_options(*c, o->split);
  c->add_option("--threads", o->threads, "Samples registered at once")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  add_registration_options(*c, o->registration);
  c->get_option("--policy")->description(
      "The policies to register with (default: all three, which Fig. 6 compares); the first is "
      "FP(Vis)+SHR's in Fig. 7 and Table 2");
  c->callback([o] { report(*o); });
}

}  // namespace shr::app
