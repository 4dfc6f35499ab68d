// shr bench: the cost of one registration against the cost of its bare score evaluations.
#include <chrono>
#include <cstdio>

#include "commands.h"
#include "detector_input.h"
#include "registration_options.h"
#include "result_files.h"
#include "run_metadata.h"
#include "shr/evaluation/evaluation.h"
#include "shr/model/face_model_io.h"
#include "shr/registration/inner_loop_floor.h"
#include "shr/synthetic/synthetic_world.h"

namespace shr::app {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// FP-net's and NFP-net's forward pass on a face crop, against the run's baseline.
void bench_detectors(const DetectorOptions& o, const cv::Mat& crop, int count, int threads,
                     double baseline_ms) {
  torch_threads(threads);
  DetectorContext detectors(o);
  double fp_ms = 0, nfp_ms = 0;
  for (int i = -2; i < count; ++i) {  // two warm-up runs
    auto t0 = Clock::now();
    detectors.fp().run(crop);
    const double f = ms_since(t0);
    t0 = Clock::now();
    detectors.nfp().run(crop);
    const double n = ms_since(t0);
    if (i >= 0) fp_ms += f, nfp_ms += n;
  }
  fp_ms /= count, nfp_ms /= count;
  std::printf("detectors on %d thread%s (a %dx%d crop, resized to the networks' input%s), libtorch %s on %s:\n",
              threads, threads > 1 ? "s" : "", crop.cols, crop.rows, o.flip_test ? ", and mirrored" : "",
              torch_runtime().version().c_str(), torch_runtime().blas().c_str());
  std::printf("  FP-net  %8.2f ms per face, %5.2f x the baseline (%s)\n", fp_ms, fp_ms / baseline_ms, o.fp_net.c_str());
  std::printf("  NFP-net %8.2f ms per face, %5.2f x the baseline (%s)\n", nfp_ms, nfp_ms / baseline_ms, o.nfp_net.c_str());
  std::printf("  both    %8.2f ms per face, %5.2f x the baseline\n", fp_ms + nfp_ms, (fp_ms + nfp_ms) / baseline_ms);
}

void bench(RegistrationOptions options, const std::string& model_ref, int count,
           const DetectorOptions* detectors, int detector_threads, const ResultFiles& files) {
  options.settings.model = model_ref;
  const RegistrationSetup setup = options.setup();
  const FaceModel model = load_face_model(model_ref);
  SynthConfig config;
  config.occlusion_levels = {0.16f};
  std::vector<Sample> samples;
  for (int i = 0; i < count; ++i) samples.push_back(synthesize(model, model_ref, config, 1, i));
  const RefinementParams& p = setup.settings().params;
  const int hypotheses = p.iterations * p.steps * static_cast<int>(p.sp_fps.size());

  const std::vector<std::string>& policies = options.policies;
  const std::vector<PolicyKind> kinds = options.policy_kinds();
  std::vector<double> register_ms(policies.size());
  double score_ms = 0, maps_ms = 0, floor_ms = 0;
  const auto network = std::find(kinds.begin(), kinds.end(), PolicyKind::Network);
  std::vector<ResultRow> rows;
  for (const Sample& s : samples) {
    const RegistrationModel m = setup.model_for(s);
    auto t0 = Clock::now();
    const ScoreMaps maps = ScoreMaps::from(s, p.blur);  // once per image, for every policy
    maps_ms += ms_since(t0);
    RegistrationInput in = setup.input_for(s, m);
    in.maps = &maps;
    Trace t;
    for (size_t k = 0; k < policies.size(); ++k) {
      refine(in, *setup.make_policy(kinds[k], &s), p);  // warm caches
      const auto policy = setup.make_policy(kinds[k], &s);
      t0 = Clock::now();
      t = refine(in, *policy, p);
      const double ms = ms_since(t0);
      register_ms[k] += ms;
      for (ResultRow& r : result_rows(s, t, evaluate(s, m, t), policies[k], k == 0, static_cast<float>(ms)))
        rows.push_back(std::move(r));
    }
    if (network != kinds.end() && !t.moves.empty()) {
      const auto policy = setup.make_policy(PolicyKind::Network, &s);
      run_inner_loop_floor(m, maps, t, *policy, p, p.step_fraction * s.omega());  // warm
      t0 = Clock::now();
      run_inner_loop_floor(m, maps, t, *policy, p, p.step_fraction * s.omega());
      floor_ms += ms_since(t0);
    }
    // The same number of bare evaluations: fit x_h, project the landmarks, score.
    float sink = 0;
    t0 = Clock::now();
    for (int h = 0; h < hypotheses; ++h) {
      const WeakPerspective pose =
          fit_hypothesis(m, p.sp_fps, t.init.positions, t.detected_fps, t.visible);
      sink += alignment_score(maps, project_hypothesis(m, pose), t.visible, p.weights).s;
    }
    score_ms += ms_since(t0);
    if (sink == 12345.0f) std::printf(" ");  // keep the loop
  }
  Metadata metadata = run_metadata(options, {"synthetic: " + std::to_string(count) + " samples at 16 % occlusion, seed 1"});
  metadata.emplace_back("baseline_ms_per_image", std::to_string(score_ms / count));
  write_result_files(files, rows, metadata);
  if (files.quiet) return;  // --detectors excludes --quiet
  std::printf("model %s, %d samples, %d hypotheses each, one thread\n", model.name.c_str(), count,
              hypotheses);
  std::printf("%d bare score evaluations: %8.2f ms per image (the baseline)\n", hypotheses,
              score_ms / count);
  std::printf("maps blurred and validated:  %8.2f ms per image (once, shared by the policies)\n",
              maps_ms / count);
  if (floor_ms > 0)
    std::printf("inner-loop floor:            %8.2f ms per image (a policy step, fit, projection, "
                "score and state a move)\n", floor_ms / count);
  for (size_t k = 0; k < policies.size(); ++k) {
    std::printf("registration, %-8s %8.2f ms per image, %5.2f x the baseline", policies[k].c_str(),
                register_ms[k] / count, register_ms[k] / std::max(1e-9, score_ms));
    if (k > 0)
      std::printf(", %5.2f x %s", register_ms[k] / std::max(1e-9, register_ms[0]),
                  policies[0].c_str());
    if (floor_ms > 0) std::printf(", %5.2f x the floor", register_ms[k] / floor_ms);
    std::printf("\n");
  }
  std::printf(
      "(greedy scores 4 look-ahead hypotheses a move; a network scores one and runs its layers; "
      "both compute the state)\n");
  if (detectors)
    bench_detectors(*detectors, samples.front().image, count, detector_threads, score_ms / count);
}

}  // namespace

void add_bench_command(CLI::App& cli) {
  auto options = std::make_shared<RegistrationOptions>();
  auto model = std::make_shared<std::string>("default");
  auto count = std::make_shared<int>(10);
  CLI::App* c = cli.add_subcommand(
      "bench",
      "Time one full registration (N*T1*T2 hypotheses) on synthetic samples, on one thread, "
      "against the same number of bare score evaluations measured in the same run");
  c->add_option("--count", *count, "Samples to time")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  add_registration_options(*c, *options);
  c->remove_option(c->get_option("--model"));
  c->add_option("--model", *model, "Face model")->capture_default_str();
  auto detectors = std::make_shared<DetectorOptions>();
  auto with_detectors = std::make_shared<bool>(false);
  auto detector_threads = std::make_shared<int>(2);
  c->add_flag("--detectors", *with_detectors,
              "Also time FP-net's and NFP-net's forward pass per face (--fp-net, --nfp-net)");
  c->add_option("--detector-threads", *detector_threads, "libtorch threads for --detectors")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  c->add_option("--fp-net", detectors->fp_net, "FP-net for --detectors")->capture_default_str();
  c->add_option("--nfp-net", detectors->nfp_net, "NFP-net for --detectors")->capture_default_str();
  c->add_flag("--flip-test", detectors->flip_test,
              "Time --detectors with the mirrored crop's pass too (shr maps --flip-test)");
  auto files = std::make_shared<ResultFiles>();
  add_result_file_options(*c, *files);
  c->get_option("--quiet")->excludes("--detectors");
  c->callback([options, model, count, detectors, with_detectors, detector_threads, files] {
    bench(*options, *model, *count, *with_detectors ? detectors.get() : nullptr, *detector_threads, *files);
  });
}

}  // namespace shr::app
