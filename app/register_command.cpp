// shr register SAMPLE_OR_DATASET: SHR on one sample or a whole dataset (or one shard of it).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "batch_errors.h"
#include "commands.h"
#include "dataset_tables.h"
#include "detector_input.h"
#include "progress.h"
#include "registration_export.h"
#include "registration_runs.h"
#include "registration_options.h"
#include "result_files.h"
#include "shard_option.h"
#include "run_metadata.h"
#include "shr/baselines/dlib_baseline.h"
#include "shr/baselines/dlib_face_detector.h"
#include "shr/common/parallel.h"
#include "shr/data/sample_io.h"
#include "shr/evaluation/evaluation.h"
#include "shr/evaluation/metrics.h"
#include "shr/evaluation/results.h"
#include "shr/evaluation/shard_result.h"
#include "shr/registration/trace_io.h"

namespace shr::app {

namespace {

namespace fs = std::filesystem;

LandmarkErrors landmark_errors(const Sample& s, const Evaluation& r) {
  const std::string from = box_from(s);
  LandmarkErrors e;
  e.fp_net = r.fp_net_errors, e.occluded = r.occluded, e.box_from = from, e.crop_from_truth = from == "truth";
  return e;
}

// dlib's errors; with --crop truth, on the true landmark box.
void add_dlib_errors(const Sample& s, const DlibShapePredictor& dlib, bool oracle, LandmarkErrors& e) {
  const DlibErrors d = dlib_errors(s, dlib, oracle);
  e.dlib = d.errors, e.dlib_missed = d.missed;
  if (!oracle) e.dlib_on_detector = dlib_on_detector_errors(s, dlib);
}

// The rows of one sample and policy (results.h), with dlib's after the baselines.
void add_result_rows(const Sample& s, const Trace& t, const Evaluation& r, const std::string& policy,
                     bool first, float ms, const LandmarkErrors* dlib, std::vector<ResultRow>& rows) {
  for (ResultRow& row : result_rows(s, t, r, policy, first, ms)) rows.push_back(std::move(row));
  if (first && dlib && dlib->dlib.size())
    rows.push_back(landmark_row(s.id, r.occlusion, kDlibMethod, dlib->dlib, r.occluded));
  if (first && dlib && dlib->dlib_on_detector.size())
    rows.push_back(landmark_row(s.id, r.occlusion, kDlibOnDetectorMethod, dlib->dlib_on_detector, r.occluded));
}

void print_pose(const char* what, const ScoredPose& p, const HypothesisFigures& f) {
  const Eigen::Vector3f a = p.pose.angles();
  std::printf("%-14s yaw %6.1f pitch %6.1f roll %6.1f  s %.4f (s1 %.3f s2 %.3f s3 %.3f)", what,
              a[0], a[1], a[2], p.score.s, p.score.s1, p.score.s2, p.score.s3);
  if (f.nrme) std::printf("  NRME %.4f  NME(19 FPs) %.4f", *f.nrme, *f.nme);
  if (p.fallback) std::printf("  (FP(All)'s: %s)", unfitted_reason(p));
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
    if (dlib && dlib->dlib_missed) std::printf("%-14s its face detector found no face\n", "dlib");
    else if (dlib) print_landmarks("dlib", dlib->dlib);
    if (dlib && dlib->dlib_on_detector.size()) print_landmarks("dlib, our box", dlib->dlib_on_detector);
  }
  print_pose(("+SHR " + policy).c_str(), t.best, r.best);
  if (s.truth) print_landmarks(("FP-net+SHR " + policy).c_str(), r.shr_errors);
  std::printf(
      "%-14s %zu hypotheses; the best is %s (%.1f ms)\n", "", t.moves.size(),
      t.best_move < 0 ? "the initial one" : ("move " + std::to_string(t.best_move + 1)).c_str(), ms);
}

// Prints what a registration of one sample found (unless quiet) and returns its rows.
std::vector<ResultRow> register_sample(const RegistrationOptions& options, const RegistrationSetup& setup,
                                       DetectorContext& detectors, const DlibShapePredictor* dlib,
                                       const Sample& s, const std::string& trace_dir, bool quiet,
                                       const ExportOptions& exports) {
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

// What the face detector gave of a sample's face: "landmark box X Y W H; face box X Y W H,
// score S" (the score and face box where the provenance records the detection).
std::string face_record(const Sample& s) {
  const cv::Rect2f b = face_box(s);
  char text[200];
  std::snprintf(text, sizeof text, "landmark box %.0f %.0f %.0f %.0f", b.x, b.y, b.width, b.height);
  std::string record = text;
  const nlohmann::json p = nlohmann::json::parse(s.provenance, nullptr, false);
  if (p.is_object() && p.contains("face") && p["face"].is_object()) {
    const nlohmann::json& f = p["face"];
    const std::vector<float> box = f.value("box", std::vector<float>{});
    if (box.size() == 4) {
      std::snprintf(text, sizeof text, "; face box %.0f %.0f %.0f %.0f, score %.3f", box[0], box[1], box[2], box[3],
                    f.value("score", 0.0f));
      record += text;
    }
  }
  return record;
}

// Registers each face of a photo (or the one chosen), or one sample, and returns their rows;
// each face's box and score go into `metadata` ("face ID").
std::vector<ResultRow> register_one(const RegistrationOptions& options, const RegistrationSetup& setup,
                                    DetectorContext& detectors, const DlibShapePredictor* dlib,
                                    const std::string& path, const std::string& trace_dir, bool quiet,
                                    const ExportOptions& exports, Metadata& metadata) {
  const std::vector<Sample> faces = detectors.read_every_face(path);
  std::vector<ResultRow> rows;
  for (size_t k = 0; k < faces.size(); ++k) {
    if (box_from(faces[k]) == "detected") metadata.emplace_back("face " + faces[k].id, face_record(faces[k]));
    if (!quiet && faces.size() > 1)
      std::printf("%sface %zu of %zu: %s, %s\n", k ? "\n" : "", k + 1, faces.size(), faces[k].id.c_str(),
                  face_record(faces[k]).c_str());
    for (ResultRow& r : register_sample(options, setup, detectors, dlib, faces[k], trace_dir, quiet, exports))
      rows.push_back(std::move(r));
  }
  return rows;
}

// A dataset entry's figures, registered with each policy (its traces and exports written).
SampleFigures dataset_figures(const RegistrationOptions& options, const RegistrationSetup& setup,
                              DetectorContext& detectors, const DlibShapePredictor* dlib, const std::string& entry,
                              const std::string& trace_dir, const ExportOptions& exports) {
  const std::vector<std::string>& policies = options.policies;
  const std::vector<PolicyKind> kinds = options.policy_kinds();
  const Sample s = detectors.read(entry, std::nullopt, dlib ? ImagePixels::Decoded : ImagePixels::Skipped);
  const RegistrationModel model = setup.model_for(s);
  SampleFigures row;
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
  return row;
}

// Registers a dataset's entries (one shard's, when given) and prints their tables (unless
// quiet); the result has no metadata yet.
ShardResult register_dataset(const RegistrationOptions& options, const RegistrationSetup& setup,
                             DetectorContext& detectors, const DlibShapePredictor* dlib, const std::string& dir,
                             const std::string& trace_dir, int threads, bool per_fp, bool quiet,
                             const ExportOptions& exports, const std::optional<Shard>& shard) {
  const std::vector<std::string> entries = list_dataset(dir);
  const std::vector<std::string>& policies = options.policies;
  const DetectorOptions& d = detectors.options();
  ShardResult result{shard.value_or(Shard{}), {}, policies, d.crop == "truth" ? "truth" : d.face_detector,
                     static_cast<int>(entries.size()),
                     listing_hash(entries), {}};
  const std::vector<int> places = entries_of(entries, shard, threads);
  if (shard && !quiet)
    std::printf("shard %s: %zu of the dataset's %zu entries%s\n", shard_text(*shard).c_str(), places.size(),
                entries.size(), places.empty() ? " (none: an empty result)" : "");
  Progress progress("register", static_cast<int>(places.size()));
  const auto start = std::chrono::steady_clock::now();
  result.samples.resize(places.size());
  std::mutex stderr_mutex;
  if (!trace_dir.empty()) fs::create_directories(trace_dir);
  parallel_for(static_cast<int>(places.size()), threads, [&](int i) {
    ShardSample& sample = result.samples[i];
    sample.entry = places[i];
    try {
      sample.figures = dataset_figures(options, setup, detectors, dlib, entries[sample.entry], trace_dir, exports);
    } catch (const std::exception& e) {
      const std::lock_guard<std::mutex> lock(stderr_mutex);
      const auto* missed = dynamic_cast<const NoFaceFound*>(&e);
      if (missed && missed->occlusion) {  // counted by the tables, not an error
        sample.not_found = *missed->occlusion;
        std::fprintf(stderr, "not found: %s\n", e.what());
      } else {
        sample.error = entry_error(entries[sample.entry], e.what());
        std::fprintf(stderr, "error: %s\n", sample.error.c_str());
      }
    }
    progress.advance();
  });
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!quiet && !places.empty()) {
    print_dataset_tables(result.samples, policies, result.crop, per_fp);
    std::printf("read and registered %zu samples in %.2f s: %.0f images/s on %d thread%s\n", places.size(),
                seconds, static_cast<double>(places.size()) / seconds, threads, threads > 1 ? "s" : "");
  }
  return result;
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
  auto shard = std::make_shared<std::optional<Shard>>();
  add_shard_option(*c, *shard,
                   "Register only the dataset's shard I of N (0 <= I < N; a sample is in the shard its "
                   "id's FNV-1a hash modulo N says) and write the shard's result, which shr merge "
                   "reads, as --json")
      ->needs(c->get_option("--json"));
  c->callback([options, target, trace_dir, threads, detector_options, with_dlib, per_fp, files, exports, shard] {
    const bool dataset = fs::is_directory(*target);
    if (*shard && !dataset) throw std::runtime_error("--shard: " + *target + " is one sample, not a dataset folder");
    prepare_exports(*exports);
    const RegistrationSetup setup = options->setup();
    DetectorContext detectors(*detector_options);
    std::unique_ptr<DlibShapePredictor> dlib;
    if (*with_dlib) dlib = std::make_unique<DlibShapePredictor>();
    Metadata metadata = run_metadata(*options, {*target});
    if (!dataset) {
      const std::vector<ResultRow> rows =
          register_one(*options, setup, detectors, dlib.get(), *target, *trace_dir, files->quiet, *exports, metadata);
      write_result_files(*files, rows, metadata);
      return;
    }
    ShardResult r = register_dataset(*options, setup, detectors, dlib.get(), *target, *trace_dir, *threads, *per_fp,
                                     files->quiet, *exports, *shard);
    r.metadata = metadata;
    if (*shard) write_shard_files(*files, r);
    else write_result_files(*files, sample_rows(r.samples), metadata);
    check_all_registered(r.samples);
  });
}

}  // namespace shr::app
