// shr register SAMPLE_OR_DATASET: SHR on one sample or a whole dataset.
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "commands.h"
#include "progress.h"
#include "registration_options.h"
#include "shr/metrics.h"
#include "shr/parallel.h"
#include "shr/sample_io.h"
#include "shr/trace_io.h"

namespace shr::app {

namespace {

namespace fs = std::filesystem;

struct Result {
  float occlusion = 0;  // the occluded fraction of the ROI
  float s_all = 0, s_vis = 0, s_shr = 0;
  float nrme_all = -1, nrme_vis = -1, nrme_shr = -1;  // -1: no ground truth
  float nme_all = -1, nme_vis = -1, nme_shr = -1;     // of the 19 projected FPs
};

float occluded_fraction(const Sample& s) {
  if (!s.truth) return 0;
  float a = 0;
  for (const Occluder& o : s.truth->occluders) a += o.rect.area();
  return a / std::max(1.0f, s.roi.area());
}

Result evaluate(const Sample& s, const RegistrationModel& model, const Trace& t) {
  Result r;
  r.occlusion = occluded_fraction(s);
  r.s_all = t.fp_all.score.s, r.s_vis = t.fp_vis.score.s, r.s_shr = t.best.score.s;
  if (s.truth && s.truth->pose) {
    const float w = s.omega();
    const auto fp_nme = [&](const WeakPerspective& p) {
      return nme(p.project(model.fps), s.truth->fps, w);
    };
    if (t.fp_all.valid)
      r.nrme_all = nrme(model, t.fp_all.pose, *s.truth, w), r.nme_all = fp_nme(t.fp_all.pose);
    if (t.fp_vis.valid)
      r.nrme_vis = nrme(model, t.fp_vis.pose, *s.truth, w), r.nme_vis = fp_nme(t.fp_vis.pose);
    r.nrme_shr = nrme(model, t.best.pose, *s.truth, w);
    r.nme_shr = fp_nme(t.best.pose);
  }
  return r;
}

void print_pose(const char* what, const ScoredPose& p, float nrme_value, float nme_value) {
  if (!p.valid) {
    std::printf("%-14s (too few points)\n", what);
    return;
  }
  const Eigen::Vector3f a = p.pose.angles();
  std::printf("%-14s yaw %6.1f pitch %6.1f roll %6.1f  s %.4f (s1 %.3f s2 %.3f s3 %.3f)", what,
              a[0], a[1], a[2], p.score.s, p.score.s1, p.score.s2, p.score.s3);
  if (nrme_value >= 0) std::printf("  NRME %.4f  NME(19 FPs) %.4f", nrme_value, nme_value);
  std::printf("\n");
}

std::string trace_path(const std::string& dir, const std::string& id,
                       const std::vector<std::string>& policies, const std::string& policy) {
  const std::string suffix = policies.size() > 1 ? "." + policy : "";
  return (fs::path(dir) / (id + suffix + ".trace.json")).string();
}

void register_one(RegistrationContext& ctx, const std::string& path, const std::string& trace_dir) {
  const Sample s = read_dataset_entry(path);
  const RegistrationModel model = ctx.model_for(s);
  const std::vector<std::string>& policies = ctx.options().policies;
  for (size_t k = 0; k < policies.size(); ++k) {
    const Trace t = refine(ctx.input_for(s, model), *ctx.make_policy(policies[k]),
                           ctx.options().params);
    const Result r = evaluate(s, model, t);
    if (k == 0) {
      const int visible = static_cast<int>(std::count(t.visible.begin(), t.visible.end(), true));
      std::printf("sample %s: %d of 19 FPs judged visible; SPs by %s (head yaw %.1f)\n",
                  s.id.c_str(), visible, t.init.method.c_str(), t.init.yaw);
      if (s.truth && s.truth->fp_visibility) {
        int right = 0;
        for (int f = 0; f < kNumFPs; ++f) right += t.visible[f] == s.truth->fp_visibility->visible(f);
        std::printf("visibility: %d of 19 decisions agree with the ground truth\n", right);
      }
      print_pose("FP(All)", t.fp_all, r.nrme_all, r.nme_all);
      print_pose("FP(Vis)", t.fp_vis, r.nrme_vis, r.nme_vis);
    }
    print_pose(("+SHR " + policies[k]).c_str(), t.best, r.nrme_shr, r.nme_shr);
    std::printf(
        "%-14s %zu hypotheses; the best is %s\n", "", t.moves.size(),
        t.best_move < 0 ? "the initial one" : ("move " + std::to_string(t.best_move + 1)).c_str());
    if (!trace_dir.empty()) {
      fs::create_directories(trace_dir);
      const std::string out = trace_path(trace_dir, s.id, policies, policies[k]);
      write_trace(out, t);
      std::printf("wrote %s\n", out.c_str());
    }
  }
  if (s.truth && s.truth->pose) {
    std::printf("%-14s yaw %6.1f pitch %6.1f roll %6.1f\n", "truth", s.truth->pose->yaw,
                s.truth->pose->pitch, s.truth->pose->roll);
  }
}

// Column c of a table row: FP(All), FP(Vis), then +SHR with each policy.
struct Row {
  float occlusion = 0;
  std::vector<float> score, error;  // error -1: no ground truth
};

void print_table(const std::map<int, std::vector<Row>>& by_level,
                 const std::vector<std::string>& policies) {
  std::vector<std::string> columns{"FP(All)", "FP(Vis)"};
  for (const std::string& p : policies) columns.push_back(policies.size() > 1 ? "+" + p : "+SHR");
  const int width = 9 * static_cast<int>(columns.size());
  std::printf("\n%-9s %7s  %-*s  %-*s\n", "occluded", "samples", width, "mean score s", width,
              "mean NRME");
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
    for (const Row& r : rows) {
      for (size_t c = 0; c < n; ++c) {
        score[c] += r.score[c];
        if (r.error[c] >= 0) error[c] += r.error[c], ++known[c];
      }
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
    std::printf("\n");
  }
}

void register_dataset(RegistrationContext& ctx, const std::string& dir,
                      const std::string& trace_dir, int threads) {
  const std::vector<std::string> entries = list_dataset(dir);
  const std::vector<std::string>& policies = ctx.options().policies;
  Progress progress("register", static_cast<int>(entries.size()));
  std::vector<std::optional<Row>> rows(entries.size());
  std::mutex stderr_mutex;
  int failed = 0;
  if (!trace_dir.empty()) fs::create_directories(trace_dir);
  parallel_for(static_cast<int>(entries.size()), threads, [&](int i) {
    try {
      const Sample s = read_dataset_entry(entries[i]);
      const RegistrationModel model = ctx.model_for(s);
      Row row;
      for (const std::string& name : policies) {
        const Trace t = refine(ctx.input_for(s, model), *ctx.make_policy(name), ctx.options().params);
        const Result r = evaluate(s, model, t);
        if (row.score.empty()) {
          row.occlusion = r.occlusion;
          row.score = {r.s_all, r.s_vis}, row.error = {r.nrme_all, r.nrme_vis};
        }
        row.score.push_back(r.s_shr), row.error.push_back(r.nrme_shr);
        if (!trace_dir.empty()) write_trace(trace_path(trace_dir, s.id, policies, name), t);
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
  std::map<int, std::vector<Row>> by_level;  // occlusion in whole percent
  for (auto& r : rows) {
    if (r) by_level[static_cast<int>(std::lround(100 * r->occlusion))].push_back(std::move(*r));
  }
  print_table(by_level, policies);
  if (failed) throw std::runtime_error(std::to_string(failed) + " samples could not be registered");
}

}  // namespace

void add_register_command(CLI::App& cli) {
  auto options = std::make_shared<RegistrationOptions>();
  auto target = std::make_shared<std::string>();
  auto trace_dir = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  CLI::App* c = cli.add_subcommand(
      "register",
      "Register the face model to a sample (its .json or .pts) or to every sample of a dataset "
      "with SHR; print the poses and scores of FP(All), FP(Vis) and FP(Vis)+SHR, and their "
      "NRME where the truth is known (a dataset: a table by occlusion level, one +SHR column per "
      "--policy)");
  c->add_option("SAMPLE_OR_DATASET", *target, "A sample's .json, or a dataset folder")->required();
  c->add_option("--trace", *trace_dir, "Folder to write each sample's trace into (ID.trace.json)");
  c->add_option("--threads", *threads, "Samples registered at once (a dataset)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  add_registration_options(*c, *options);
  c->callback([options, target, trace_dir, threads] {
    RegistrationContext ctx(*options);
    if (fs::is_directory(*target)) {
      register_dataset(ctx, *target, *trace_dir, *threads);
    } else {
      register_one(ctx, *target, *trace_dir);
    }
  });
}

}  // namespace shr::app
