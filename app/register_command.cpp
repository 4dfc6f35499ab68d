// shr register SAMPLE_OR_DATASET: SHR on one sample or a whole dataset.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "commands.h"
#include "detector_input.h"
#include "percent.h"
#include "progress.h"
#include "registration_export.h"
#include "registration_runs.h"
#include "registration_options.h"
#include "result_files.h"
#include "run_metadata.h"
#include "shr/baselines/dlib_baseline.h"
#include "shr/baselines/dlib_face_detector.h"
#include "shr/common/parallel.h"
#include "shr/data/sample_io.h"
#include "shr/evaluation/evaluation.h"
#include "shr/evaluation/metrics.h"
#include "shr/evaluation/results.h"
#include "shr/evaluation/summary.h"
#include "shr/registration/trace_io.h"

namespace shr::app {

namespace {

namespace fs = std::filesystem;

// The 19 FPs' errors over ω of one face (the paper's Table 2): FP-net's detections, FP-net+SHR
// with each policy, dlib's when asked; and which FPs the truth says are occluded. Where the
// networks' crop came from (detector_input.h's box_from), and whether it and dlib's box were
// the true landmark box's (a fallback, or --crop truth).
struct LandmarkErrors {
  Eigen::VectorXf fp_net, dlib;
  std::vector<Eigen::VectorXf> shr;
  std::array<bool, kNumFPs> occluded{};
  std::string box_from;
  bool crop_from_truth = false, dlib_from_truth = false;
};

LandmarkErrors landmark_errors(const Sample& s, const Evaluation& r) {
  const std::string from = box_from(s);
  return {r.fp_net_errors, {}, {}, r.occluded, from, from == "truth" || from == kNoDetection, false};
}

// dlib's errors; with --crop truth, on the true landmark box.
void add_dlib_errors(const Sample& s, const DlibShapePredictor& dlib, bool oracle, LandmarkErrors& e) {
  const DlibErrors d = dlib_errors(s, dlib, oracle);
  e.dlib = d.errors, e.dlib_from_truth = d.box_from_truth;
}

// The rows of one sample and policy (results.h), with dlib's after the baselines.
void add_result_rows(const Sample& s, const Trace& t, const Evaluation& r, const std::string& policy,
                     bool first, float ms, const LandmarkErrors* dlib, std::vector<ResultRow>& rows) {
  for (ResultRow& row : result_rows(s, t, r, policy, first, ms)) rows.push_back(std::move(row));
  if (first && dlib && dlib->dlib.size())
    rows.push_back(landmark_row(s.id, r.occlusion, kDlibMethod, dlib->dlib, r.occluded));
}

void print_pose(const char* what, const ScoredPose& p, const HypothesisFigures& f) {
  const Eigen::Vector3f a = p.pose.angles();
  std::printf("%-14s yaw %6.1f pitch %6.1f roll %6.1f  s %.4f (s1 %.3f s2 %.3f s3 %.3f)", what,
              a[0], a[1], a[2], p.score.s, p.score.s1, p.score.s2, p.score.s3);
  if (f.nrme) std::printf("  NRME %.4f  NME(19 FPs) %.4f", *f.nrme, *f.nme);
  if (p.fallback) std::printf("  (FP(All)'s: fewer than 4 FPs judged visible)");
  std::printf("\n");
}

std::string trace_path(const std::string& dir, const std::string& id,
                       const std::vector<std::string>& policies, const std::string& policy) {
  return result_path(dir, id, policies, policy, "trace.json");
}

void print_landmarks(const char* what, const Eigen::VectorXf& errors) {
  std::printf("%-14s NME(19 FPs) %.4f\n", what, errors.mean());
}

// What one policy's registration of a sample found, after the baselines for the first.
void print_registration(const Sample& s, const Trace& t, const Evaluation& r, const std::string& policy,
                        float ms, bool first, const LandmarkErrors* dlib) {
  if (first) {
    const int visible = static_cast<int>(std::count(t.visible.begin(), t.visible.end(), true));
    std::printf("sample %s: %d of 19 FPs judged visible; SPs by %s (head yaw %.1f)\n",
                s.id.c_str(), visible, t.init.method.c_str(), t.init.yaw);
    if (r.visibility_errors) {
      std::printf("visibility: %d of 19 decisions agree with the ground truth\n",
                  kNumFPs - *r.visibility_errors);
    }
    print_pose("FP(All)", t.fp_all, r.fp_all);
    print_pose("FP(Vis)", t.fp_vis, r.fp_vis);
    if (s.truth) print_landmarks("FP-net", r.fp_net_errors);
    if (dlib) print_landmarks(dlib->dlib_from_truth ? "dlib (true box)" : "dlib", dlib->dlib);
  }
  print_pose(("+SHR " + policy).c_str(), t.best, r.best);
  if (s.truth) print_landmarks(("FP-net+SHR " + policy).c_str(), r.shr_errors);
  std::printf(
      "%-14s %zu hypotheses; the best is %s (%.1f ms)\n", "", t.moves.size(),
      t.best_move < 0 ? "the initial one" : ("move " + std::to_string(t.best_move + 1)).c_str(), ms);
}

// Prints what a registration of one sample found (unless quiet) and returns its rows.
std::vector<ResultRow> register_one(const RegistrationOptions& options, const RegistrationSetup& setup,
                                    DetectorContext& detectors, const DlibShapePredictor* dlib,
                                    const std::string& path, const std::string& trace_dir, bool quiet,
                                    const ExportOptions& exports) {
  const Sample s = detectors.read(path);
  const RegistrationModel model = setup.model_for(s);
  const std::vector<std::string>& policies = options.policies;
  std::vector<ResultRow> rows;
  std::optional<LandmarkErrors> dlib_errors;
  for (size_t k = 0; k < policies.size(); ++k) {
    const auto [t, ms] = timed_registration(setup, s, model, options.policy_kinds()[k]);
    const Evaluation r = evaluate(s, model, t);
    if (k == 0 && s.truth && dlib) {
      add_dlib_errors(s, *dlib, detectors.options().crop == "truth", dlib_errors.emplace());
    }
    add_result_rows(s, t, r, policies[k], k == 0, ms, dlib_errors ? &*dlib_errors : nullptr, rows);
    if (!quiet) print_registration(s, t, r, policies[k], ms, k == 0, dlib_errors ? &*dlib_errors : nullptr);
    if (!trace_dir.empty()) {
      fs::create_directories(trace_dir);
      const std::string out = trace_path(trace_dir, s.id, policies, policies[k]);
      write_trace(out, t);
      if (!quiet) std::printf("wrote %s\n", out.c_str());
    }
    for (const std::string& out : export_registration(exports, s, model, t, policies, policies[k]))
      if (!quiet) std::printf("wrote %s\n", out.c_str());
  }
  if (!quiet && s.truth && s.truth->pose) {
    std::printf("%-14s yaw %6.1f pitch %6.1f roll %6.1f\n", "truth", s.truth->pose->yaw,
                s.truth->pose->pitch, s.truth->pose->roll);
  }
  return rows;
}

// Column c of a table row: FP(All), FP(Vis), then +SHR with each policy.
struct Row {
  float occlusion = 0;
  std::vector<float> score;
  std::vector<std::optional<float>> error;  // none: no ground truth
  bool fallback = false;  // too few FPs judged visible: FP(Vis) and +SHR are FP(All)
  // Each FP's decision against the truth's, where it has visibility.
  std::optional<std::array<OcclusionDecisions, kNumFPs>> visibility;
  std::optional<LandmarkErrors> landmarks;
  std::vector<ResultRow> results;  // results.h's rows of every method
};

// One line of the landmark table: a method's faces at one occlusion level, and how many of
// them it was given the true landmark box for.
void print_landmark_line(int level, const std::string& method,
                         const std::vector<const LandmarkErrors*>& faces,
                         const std::function<const Eigen::VectorXf&(const LandmarkErrors&)>& errors,
                         bool LandmarkErrors::*from_truth) {
  std::vector<Eigen::VectorXf> per_face;
  std::vector<std::array<bool, kNumFPs>> occluded;
  int occluded_count = 0, true_boxes = 0;
  for (const LandmarkErrors* f : faces) {
    per_face.push_back(errors(*f)), occluded.push_back(f->occluded);
    occluded_count += static_cast<int>(std::count(f->occluded.begin(), f->occluded.end(), true));
    true_boxes += f->*from_truth;
  }
  const LandmarkSummary s = summarise_landmarks(per_face, occluded);
  std::printf("%7d%%  %-26s %6zu  %8.4f  ", level, method.c_str(), faces.size(), s.nme);
  if (s.occluded_nme) std::printf("%8.4f (%5d)", *s.occluded_nme, occluded_count);
  else std::printf("%8s %7s", "-", "");
  std::printf("  %6.1f%%%13d\n", 100.0 * s.failures, true_boxes);
}

// What the networks' crops (as each sample's provenance says) and dlib's boxes were, over the
// table's faces.
void print_box_rules(const std::vector<const LandmarkErrors*>& faces, const DetectorOptions& o, bool dlib) {
  int own = 0, oracle = 0, fell_back = 0, dlib_truth = 0;
  for (const LandmarkErrors* f : faces) {
    own += f->box_from.empty(), oracle += f->box_from == "truth", fell_back += f->box_from == kNoDetection;
    dlib_truth += f->dlib_from_truth;
  }
  const int n = static_cast<int>(faces.size()), cropped = n - own - oracle;
  if (own == n) std::printf("crops: the samples' own maps");
  else if (oracle == n - own) std::printf("crops: %s", crop_rule("truth").c_str());
  else std::printf("crops: %s (%d of %d faces fell back to the true box)", crop_rule("detector").c_str(), fell_back, cropped);
  if (oracle && cropped) std::printf("; %d faces by the TRUE LANDMARKS (oracle)", oracle);
  if (own && own < n) std::printf("; %d faces came with their own maps", own);
  std::printf("\n");
  if (!dlib) return;
  if (o.crop == "truth") {
    std::printf("dlib's box: TRUE LANDMARKS (oracle)\n");
  } else {
    std::printf("dlib's box: its HOG face detector's (image upsampled %dx), chosen by the same rule; "
                "else the true box by its offsets (side %.3g, drop %.3g): %d of %d faces missed\n",
                kDlibUpsample, kDlibLandmarkSide, kDlibLandmarkDrop, dlib_truth, n);
  }
}

void print_landmark_table(const std::map<int, std::vector<Row>>& by_level,
                          const std::vector<std::string>& policies, const DetectorOptions& options) {
  std::vector<const LandmarkErrors*> all;
  for (const auto& [level, rows] : by_level)
    for (const Row& r : rows)
      if (r.landmarks) all.push_back(&*r.landmarks);
  if (all.empty()) return;
  std::printf("\nlandmarks: the 19 FPs' NME over sqrt(w h) of the true landmark box; FP-net+SHR "
              "puts the registered model's projection where an FP is judged occluded\n");
  print_box_rules(all, options, all.front()->dlib.size() > 0);
  std::printf("%-9s %-26s %6s  %8s  %-16s  %s  %s\n", "occluded", "method", "faces", "NME",
              "NME occluded FPs", "failure (NME > 0.04)", "true box");
  for (const auto& [level, rows] : by_level) {
    std::vector<const LandmarkErrors*> faces;
    for (const Row& r : rows)
      if (r.landmarks) faces.push_back(&*r.landmarks);
    if (faces.empty()) continue;
    const auto crop = &LandmarkErrors::crop_from_truth;
    print_landmark_line(level, "FP-net", faces, [](const LandmarkErrors& e) -> const Eigen::VectorXf& { return e.fp_net; }, crop);
    for (size_t k = 0; k < policies.size(); ++k)
      print_landmark_line(level, policies.size() > 1 ? "FP-net+SHR " + policies[k] : "FP-net+SHR", faces,
                          [k](const LandmarkErrors& e) -> const Eigen::VectorXf& { return e.shr[k]; }, crop);
    if (faces.front()->dlib.size())
      print_landmark_line(level, "dlib (68-point predictor)", faces,
                          [](const LandmarkErrors& e) -> const Eigen::VectorXf& { return e.dlib; },
                          &LandmarkErrors::dlib_from_truth);
  }
}

void print_table(const std::map<int, std::vector<Row>>& by_level,
                 const std::vector<std::string>& policies) {
  std::vector<std::string> columns{"FP(All)", "FP(Vis)"};
  for (const std::string& p : policies) columns.push_back(policies.size() > 1 ? "+" + p : "+SHR");
  const int width = 9 * static_cast<int>(columns.size());
  std::printf("\n%-9s %7s  %-*s  %-*s  %9s  %s\n", "occluded", "samples", width, "mean score s",
              width, "mean NRME", "fallback", "judged occluded: precision recall");
  std::printf("%-9s %7s ", "", "");
  for (int twice = 0; twice < 2; ++twice) {
    std::printf(" ");
    for (const std::string& c : columns) std::printf(" %8s", c.c_str());
  }
  std::printf("\n");
  for (const auto& [level, rows] : by_level) {
    const size_t n = columns.size();
    std::vector<double> score(n), error(n);
    std::vector<int> known(n);
    int fallbacks = 0;
    std::optional<OcclusionDecisions> visibility;
    for (const Row& r : rows) {
      for (size_t c = 0; c < n; ++c) {
        score[c] += r.score[c];
        if (r.error[c]) error[c] += *r.error[c], ++known[c];
      }
      fallbacks += r.fallback;
      if (r.visibility)
        for (const OcclusionDecisions& d : *r.visibility) (visibility ? *visibility : visibility.emplace()) += d;
    }
    std::printf("%7d%%  %7zu  ", level, rows.size());
    for (size_t c = 0; c < n; ++c) std::printf(" %8.4f", score[c] / rows.size());
    std::printf(" ");
    for (size_t c = 0; c < n; ++c) {
      if (known[c]) {
        std::printf(" %8.4f", error[c] / known[c]);
      } else {
        std::printf(" %8s", "-");
      }
    }
    std::printf("  %9d", fallbacks);
    if (visibility)
      std::printf("  %9s %6s", percent(visibility->precision()).c_str(), percent(visibility->recall()).c_str());
    std::printf("\n");
  }
  std::printf("(fallback: faces with fewer than 4 FPs judged visible, where FP(Vis) and +SHR are "
              "FP(All))\n");
}

// Each FP's precision and recall of "occluded" at each occlusion level.
void print_fp_visibility(const std::map<int, std::vector<Row>>& by_level) {
  std::printf("\nvisibility per FP: precision / recall of 'occluded' (\"-\": none judged / none occluded)\n%-3s %-16s",
              "FP", "name");
  for (const auto& [level, rows] : by_level) std::printf(" %13d%%", level);
  std::printf("\n");
  for (int k = 0; k < kNumFPs; ++k) {
    std::printf("%-3d %-16s", k, std::string(fp_layout()[k].name).c_str());
    for (const auto& [level, rows] : by_level) {
      OcclusionDecisions d;
      for (const Row& r : rows)
        if (r.visibility) d += (*r.visibility)[k];
      std::printf(" %6s /%6s", percent(d.precision()).c_str(), percent(d.recall()).c_str());
    }
    std::printf("\n");
  }
}

// A dataset's rows in its order, and how many samples could not be registered.
struct Registered {
  std::vector<ResultRow> rows;
  int failed = 0;
};

// Prints the tables of a dataset's registrations (unless quiet).
Registered register_dataset(const RegistrationOptions& options, const RegistrationSetup& setup,
                                        DetectorContext& detectors, const DlibShapePredictor* dlib,
                                        const std::string& dir, const std::string& trace_dir,
                                        int threads, bool per_fp, bool quiet,
                                        const ExportOptions& exports) {
  const std::vector<std::string> entries = list_dataset(dir);
  const std::vector<std::string>& policies = options.policies;
  const std::vector<PolicyKind> kinds = options.policy_kinds();
  Progress progress("register", static_cast<int>(entries.size()));
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::optional<Row>> rows(entries.size());
  std::mutex stderr_mutex;
  int failed = 0;
  if (!trace_dir.empty()) fs::create_directories(trace_dir);
  parallel_for(static_cast<int>(entries.size()), threads, [&](int i) {
    try {
      const Sample s = detectors.read(entries[i], std::nullopt, dlib ? ImagePixels::Decoded : ImagePixels::Skipped);
      const RegistrationModel model = setup.model_for(s);
      Row row;
      for (size_t k = 0; k < kinds.size(); ++k) {
        const auto [t, ms] = timed_registration(setup, s, model, kinds[k]);
        const Evaluation r = evaluate(s, model, t);
        if (row.score.empty()) {
          row.occlusion = r.occlusion;
          row.score = {r.fp_all.s, r.fp_vis.s}, row.error = {r.fp_all.nrme, r.fp_vis.nrme};
          row.fallback = r.fp_vis.fallback || r.best.fallback;
          if (r.visibility_decisions) {
            auto& per_fp = row.visibility.emplace();
            for (int f = 0; f < kNumFPs; ++f) per_fp[f].add(!t.visible[f], r.occluded[f]);
          }
          if (s.truth) row.landmarks = landmark_errors(s, r);
          if (s.truth && dlib) add_dlib_errors(s, *dlib, detectors.options().crop == "truth", *row.landmarks);
        }
        add_result_rows(s, t, r, policies[k], k == 0, ms, row.landmarks ? &*row.landmarks : nullptr, row.results);
        row.score.push_back(r.best.s), row.error.push_back(r.best.nrme);
        if (row.landmarks) row.landmarks->shr.push_back(r.shr_errors);
        if (!trace_dir.empty()) write_trace(trace_path(trace_dir, s.id, policies, policies[k]), t);
        export_registration(exports, s, model, t, policies, policies[k]);
      }
      rows[i] = std::move(row);
    } catch (const std::exception& e) {
      const std::lock_guard<std::mutex> lock(stderr_mutex);
      std::fprintf(stderr, "error: %s\n", e.what());
      ++failed;
    }
    progress.advance();
  });
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<ResultRow> results;
  std::map<int, std::vector<Row>> by_level;
  for (auto& r : rows) {
    if (!r) continue;
    results.insert(results.end(), r->results.begin(), r->results.end());
    by_level[occlusion_percent(r->occlusion)].push_back(std::move(*r));
  }
  if (!quiet) {
    print_table(by_level, policies);
    print_landmark_table(by_level, policies, detectors.options());
    if (per_fp) print_fp_visibility(by_level);
    std::printf("read and registered %zu samples in %.2f s: %.0f images/s on %d thread%s\n", entries.size(),
                seconds, static_cast<double>(entries.size()) / seconds, threads, threads > 1 ? "s" : "");
  }
  return {results, failed};
}

}  // namespace

void add_register_command(CLI::App& cli) {
  auto options = std::make_shared<RegistrationOptions>();
  auto target = std::make_shared<std::string>();
  auto trace_dir = std::make_shared<std::string>();
  auto detector_options = std::make_shared<DetectorOptions>();
  auto with_dlib = std::make_shared<bool>(false);
  auto per_fp = std::make_shared<bool>(false);
  auto exports = std::make_shared<ExportOptions>();
  auto threads = std::make_shared<int>(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  CLI::App* c = cli.add_subcommand(
      "register",
      "Register the face model to a photo, a sample (its .json or .pts) or every sample of a "
      "dataset with SHR (entries without maps get FP-net's and NFP-net's); print the poses and "
      "scores of FP(All), FP(Vis) and FP(Vis)+SHR, their NRME where the pose is known, and the "
      "19 FPs' NME of FP-net and FP-net+SHR where the landmarks are (a dataset: tables by "
      "occlusion level, one +SHR column per --policy)");
  c->add_option("INPUT", *target, "A photo, a sample's .json or .pts, or a dataset folder")->required();
  c->add_flag("--dlib", *with_dlib,
              "Also measure dlib's 68-point shape predictor (libdlib-data), the landmark baseline, "
              "on the box of dlib's own HOG face detector as its users run it (the face matching "
              "the annotation; the true landmark box in its detector's convention where it finds "
              "none); with --crop truth, on the true landmark box");
  c->add_flag("--per-fp", *per_fp,
              "A dataset with visibility ground truth: also each FP's precision and recall of "
              "'occluded', by occlusion level");
  add_detector_options(*c, *detector_options);
  c->add_option("--trace", *trace_dir, "Folder to write each sample's trace into (ID.trace.json)");
  c->add_option("--threads", *threads, "Samples registered at once (a dataset)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  add_registration_options(*c, *options);
  auto files = std::make_shared<ResultFiles>();
  add_result_file_options(*c, *files);
  add_export_options(*c, *exports);
  c->callback([options, target, trace_dir, threads, detector_options, with_dlib, per_fp, files, exports] {
    prepare_exports(*exports);
    const RegistrationSetup setup = options->setup();
    DetectorContext detectors(*detector_options);
    std::unique_ptr<DlibShapePredictor> dlib;
    if (*with_dlib) dlib = std::make_unique<DlibShapePredictor>();
    const Registered r =
        fs::is_directory(*target)
            ? register_dataset(*options, setup, detectors, dlib.get(), *target, *trace_dir, *threads,
                               *per_fp, files->quiet, *exports)
            : Registered{register_one(*options, setup, detectors, dlib.get(), *target, *trace_dir, files->quiet, *exports)};
    write_result_files(*files, r.rows, run_metadata(*options, {*target}));
    if (r.failed) throw std::runtime_error(std::to_string(r.failed) + " samples could not be registered");
  });
}

}  // namespace shr::app
