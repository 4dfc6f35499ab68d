// shr bench: the cost of one registration against the cost of its bare score evaluations.
#include <chrono>
#include <cstdio>

#include "commands.h"
#include "registration_options.h"
#include "shr/synthetic_world.h"

namespace shr::app {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

void bench(RegistrationOptions options, const std::string& model_ref, int count) {
  options.model = model_ref;
  RegistrationContext ctx(options);
  const FaceModel model = load_face_model(model_ref);
  SynthConfig config;
  config.occlusion_levels = {0.16f};
  std::vector<Sample> samples;
  for (int i = 0; i < count; ++i) samples.push_back(synthesize(model, model_ref, config, 1, i));
  const RefinementParams& p = ctx.options().params;
  const int hypotheses = p.iterations * p.steps * static_cast<int>(p.sp_fps.size());

  const std::vector<std::string>& policies = ctx.options().policies;
  std::vector<double> register_ms(policies.size());
  double score_ms = 0;
  for (const Sample& s : samples) {
    const RegistrationModel m = ctx.model_for(s);
    const RegistrationInput in = ctx.input_for(s, m);
    Trace t;
    for (size_t k = 0; k < policies.size(); ++k) {
      refine(in, *ctx.make_policy(policies[k]), p);  // warm caches
      const auto policy = ctx.make_policy(policies[k]);
      const auto t0 = Clock::now();
      t = refine(in, *policy, p);
      register_ms[k] += ms_since(t0);
    }
    // The same number of bare evaluations: fit x_h, project the landmarks, score.
    const ScoreMaps maps = ScoreMaps::from(s, p.blur);
    float sink = 0;
    const auto t0 = Clock::now();
    for (int h = 0; h < hypotheses; ++h) {
      const WeakPerspective pose =
          fit_hypothesis(m, p.sp_fps, t.init.positions, t.detected_fps, t.visible);
      sink += alignment_score(maps, project_hypothesis(m, pose), t.visible, p.weights).s;
    }
    score_ms += ms_since(t0);
    if (sink == 12345.0f) std::printf(" ");  // keep the loop
  }
  std::printf("model %s, %d samples, %d hypotheses each, one thread\n", model.name.c_str(), count,
              hypotheses);
  std::printf("%d bare score evaluations: %8.2f ms per image (the baseline)\n", hypotheses,
              score_ms / count);
  for (size_t k = 0; k < policies.size(); ++k) {
    std::printf("registration, %-8s %8.2f ms per image, %5.2f x the baseline", policies[k].c_str(),
                register_ms[k] / count, register_ms[k] / std::max(1e-9, score_ms));
    if (k > 0)
      std::printf(", %5.2f x %s", register_ms[k] / std::max(1e-9, register_ms[0]),
                  policies[0].c_str());
    std::printf("\n");
  }
  std::printf(
      "(greedy scores 4 look-ahead hypotheses a move; a network scores one and runs its layers; "
      "both compute the state)\n");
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
  c->callback([options, model, count] { bench(*options, *model, *count); });
}

}  // namespace shr::app
