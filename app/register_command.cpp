// shr register SAMPLE_OR_DATASET: SHR on one sample or a whole dataset.
#include <cstdio>
#include <filesystem>
#include <map>

#include "commands.h"
#include "progress.h"
#include "registration_options.h"
#include "shr/metrics.h"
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

void register_one(RegistrationContext& ctx, const std::string& path, const std::string& trace_dir) {
  const Sample s = read_dataset_entry(path);
  const RegistrationModel model = ctx.model_for(s);
  const auto policy = ctx.make_policy();
  const Trace t = refine(ctx.input_for(s, model), *policy, ctx.options().params);
  const Result r = evaluate(s, model, t);
  const int visible = static_cast<int>(std::count(t.visible.begin(), t.visible.end(), true));
  std::printf("sample %s: %d of 19 FPs judged visible; SPs by %s (head yaw %.1f)\n", s.id.c_str(),
              visible, t.init.method.c_str(), t.init.yaw);
  if (s.truth && s.truth->fp_visibility) {
    int right = 0;
    for (int k = 0; k < kNumFPs; ++k) right += t.visible[k] == s.truth->fp_visibility->visible(k);
    std::printf("visibility: %d of 19 decisions agree with the ground truth\n", right);
  }
  print_pose("FP(All)", t.fp_all, r.nrme_all, r.nme_all);
  print_pose("FP(Vis)", t.fp_vis, r.nrme_vis, r.nme_vis);
  print_pose("FP(Vis)+SHR", t.best, r.nrme_shr, r.nme_shr);
  if (s.truth && s.truth->pose) {
    std::printf("%-14s yaw %6.1f pitch %6.1f roll %6.1f\n", "truth", s.truth->pose->yaw,
                s.truth->pose->pitch, s.truth->pose->roll);
  }
  std::printf(
      "%zu hypotheses; the best is %s\n", t.moves.size(),
      t.best_move < 0 ? "the initial one" : ("move " + std::to_string(t.best_move + 1)).c_str());
  if (!trace_dir.empty()) {
    fs::create_directories(trace_dir);
    const std::string out = (fs::path(trace_dir) / (s.id + ".trace.json")).string();
    write_trace(out, t);
    std::printf("wrote %s\n", out.c_str());
  }
}

void register_dataset(RegistrationContext& ctx, const std::string& dir,
                      const std::string& trace_dir) {
  const std::vector<std::string> entries = list_dataset(dir);
  Progress progress("register", static_cast<int>(entries.size()));
  std::map<int, std::vector<Result>> by_level;  // occlusion in whole percent
  int failed = 0;
  if (!trace_dir.empty()) fs::create_directories(trace_dir);
  for (const std::string& path : entries) {
    try {
      const Sample s = read_dataset_entry(path);
      const RegistrationModel model = ctx.model_for(s);
      const auto policy = ctx.make_policy();
      const Trace t = refine(ctx.input_for(s, model), *policy, ctx.options().params);
      const Result r = evaluate(s, model, t);
      by_level[static_cast<int>(std::lround(100 * r.occlusion))].push_back(r);
      if (!trace_dir.empty())
        write_trace((fs::path(trace_dir) / (s.id + ".trace.json")).string(), t);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      ++failed;
    }
    progress.advance();
  }
  progress.finish();
  std::printf("\n%-9s %7s  %-26s  %-26s\n", "occluded", "samples", "mean score s", "mean NRME");
  std::printf("%-9s %7s  %8s %8s %8s  %8s %8s %8s\n", "", "", "FP(All)", "FP(Vis)", "+SHR",
              "FP(All)", "FP(Vis)", "+SHR");
  for (const auto& [level, results] : by_level) {
    double s[3] = {}, e[3] = {};
    int ne[3] = {};
    for (const Result& r : results) {
      s[0] += r.s_all, s[1] += r.s_vis, s[2] += r.s_shr;
      const float n[3] = {r.nrme_all, r.nrme_vis, r.nrme_shr};
      for (int k = 0; k < 3; ++k) {
        if (n[k] >= 0) e[k] += n[k], ++ne[k];
      }
    }
    const double c = static_cast<double>(results.size());
    std::printf("%7d%%  %7zu  %8.4f %8.4f %8.4f", level, results.size(), s[0] / c, s[1] / c,
                s[2] / c);
    for (int k = 0; k < 3; ++k) {
      if (ne[k]) {
        std::printf(" %8.4f", e[k] / ne[k]);
      } else {
        std::printf(" %8s", "-");
      }
    }
    std::printf("\n");
  }
  if (failed) throw std::runtime_error(std::to_string(failed) + " samples could not be registered");
}

}  // namespace

void add_register_command(CLI::App& cli) {
  auto options = std::make_shared<RegistrationOptions>();
  auto target = std::make_shared<std::string>();
  auto trace_dir = std::make_shared<std::string>();
  CLI::App* c = cli.add_subcommand(
      "register",
      "Register the face model to a sample (its .json or .pts) or to every sample of a dataset "
      "with SHR; print the poses and scores of FP(All), FP(Vis) and FP(Vis)+SHR, and their "
      "NRME where the truth is known (a dataset: a table by occlusion level)");
  c->add_option("SAMPLE_OR_DATASET", *target, "A sample's .json, or a dataset folder")->required();
  c->add_option("--trace", *trace_dir, "Folder to write each sample's trace into (ID.trace.json)");
  add_registration_options(*c, *options);
  c->callback([options, target, trace_dir] {
    RegistrationContext ctx(*options);
    if (fs::is_directory(*target)) {
      register_dataset(ctx, *target, *trace_dir);
    } else {
      register_one(ctx, *target, *trace_dir);
    }
  });
}

}  // namespace shr::app
