// shr train-policy's run, in the torch plugin (learning.h).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "command_line.h"
#include "dataset_loading.h"
#include "distributed_options.h"
#include "learning_runs.h"
#include "progress.h"
#include "training_log.h"
#include "shr/common/parallel.h"
#include "shr/learn/policy_training.h"
#include "shr/model/face_model_io.h"
#include "shr/synthetic/synthetic_world.h"

namespace shr::app {

namespace {

namespace fs = std::filesystem;

// Samples held for a run, and the models registered to them: inputs point into these.
struct Episodes {
  std::vector<Sample> samples;
  std::vector<RegistrationModel> models;
  std::vector<RegistrationInput> inputs;
};

std::vector<Sample> synthesize_set(const std::string& model_ref, const SynthConfig& config,
                                   uint64_t seed, int count, int threads, const char* what) {
  const FaceModel model = load_face_model(model_ref);
  std::vector<Sample> samples(count);
  Progress progress(what, count);
  parallel_for(count, threads, [&](int i) {
    samples[i] = synthesize(model, model_ref, config, seed, i);
    progress.advance();
  });
  progress.finish();
  return samples;
}

// Samples without both sets of maps cannot be registered, so they are no episodes.
Episodes make_episodes(const RegistrationSetup& setup, std::vector<Sample> samples, const char* what) {
  const size_t before = samples.size();
  samples.erase(std::remove_if(samples.begin(), samples.end(),
                               [](const Sample& s) { return !s.fp_maps || !s.nfp_maps; }),
                samples.end());
  if (samples.empty())
    throw std::runtime_error(std::string("no ") + what + " sample has confidence maps (H_a and H_b)");
  if (samples.size() < before)
    std::fprintf(stderr, "%s: %zu of %zu samples have no maps and are left out\n", what,
                 before - samples.size(), before);
  Episodes e;
  e.samples = std::move(samples);
  e.models.reserve(e.samples.size());
  for (const Sample& s : e.samples) e.models.push_back(setup.model_for(s));
  for (size_t i = 0; i < e.samples.size(); ++i)
    e.inputs.push_back(setup.input_for(e.samples[i], e.models[i]));
  return e;
}

std::string provenance(const TrainPolicyOptions& o, const RegistrationSetup& setup, int epochs,
                       int processes) {
  const RefinementParams& p = setup.settings().params;
  nlohmann::json doc = {
      {"trained_by", "shr train-policy"},
      {"command", command_line()},
      {"data", o.data},
      {"synthetic", {{"count", o.synthetic}, {"occlusion", o.occlusion}, {"seed", o.synth_seed},
                     {"model", o.synth_model}}},
      {"epochs", epochs},
      {"processes", processes},
      {"reinforce",
       {{"batch", o.reinforce.batch}, {"learning_rate", o.reinforce.learning_rate},
        {"clip_norm", o.reinforce.clip_norm}, {"discount", o.reinforce.discount},
        {"baseline", o.baseline}, {"entropy", o.reinforce.entropy}, {"lookahead", o.reinforce.lookahead},
        {"reward", o.reward},
        {"seed", o.reinforce.seed}}},
      {"protocol",
       {{"T1", p.steps}, {"T2", p.iterations}, {"epsilon2", p.step_fraction},
        {"lambda", {p.weights.lambda1, p.weights.lambda2, p.weights.lambda3}}, {"blur", p.blur}}}};
  return doc.dump();
}

void report_line(const char* what, const BatchReport& r) {
  std::printf("%s: reward %+.5f  gain %+.5f  best s %.4f", what, r.mean_reward, r.mean_gain,
              r.mean_best);
  if (r.greedy_agreement >= 0) std::printf("  agrees with greedy %.1f%%", 100 * r.greedy_agreement);
}

}  // namespace

void run_train_policy(TrainPolicyOptions o) {
  if (o.data.empty() && o.synthetic == 0)
    throw std::runtime_error("no training data: give --data DIR and/or --synthetic N");
  // Joined first: a rank that cannot meet the others fails before it loads anything.
  const ProcessGroup group(process_group_settings(o.distributed));
  quiet_unless_rank_0(group);
  const int threads = o.reinforce.threads;
  o.reinforce.seed = o.registration.settings.params.seed;
  o.reinforce.reward =
      o.reward == "best" ? ReinforceParams::Reward::BestSoFar : ReinforceParams::Reward::Paper;
  o.reinforce.baseline = o.baseline == "none"        ? ReinforceParams::Baseline::None
                         : o.baseline == "step-mean" ? ReinforceParams::Baseline::StepMean
                                                     : ReinforceParams::Baseline::PreviousScore;
  const RegistrationSetup setup = o.registration.setup();
  const RefinementParams& protocol = setup.settings().params;

  SynthConfig config;
  config.occlusion_levels = o.occlusion;
  validate(config);
  std::vector<Sample> train_samples;
  for (const std::string& dir : o.data) {
    std::vector<Sample> s = load_whole_dataset(dir);
    std::move(s.begin(), s.end(), std::back_inserter(train_samples));
  }
  if (o.synthetic > 0) {
    std::vector<Sample> s =
        synthesize_set(o.synth_model, config, o.synth_seed, o.synthetic, threads, "synth");
    std::move(s.begin(), s.end(), std::back_inserter(train_samples));
  }
  const Episodes train_set = make_episodes(setup, std::move(train_samples), "training");
  std::optional<Episodes> validation;
  if (!o.validation.empty()) {
    validation = make_episodes(setup, load_whole_dataset(o.validation), "validation");
  } else if (o.validation_count > 0) {
    // A different seed: samples the training set never saw.
    validation = make_episodes(setup, synthesize_set(o.synth_model, config, o.synth_seed + 7919,
                                                   o.validation_count, threads, "validation"),
                               "validation");
  }

  PolicySet initial;
  if (!o.init.empty()) {
    initial = load_policy_set(o.init);
  } else {
    initial.sp_fps = protocol.sp_fps;
    for (size_t j = 0; j < initial.sp_fps.size(); ++j)
      initial.networks.push_back(PolicyNetworkWeights::initial({}, o.reinforce.seed + j));
  }
  PolicyTrainer trainer(initial, protocol, o.reinforce, &group);
  const fs::path out(o.out), checkpoint = out / "checkpoint";
  if (group.writes()) fs::create_directories(out);
  if (o.resume) {
    trainer.load_checkpoint(checkpoint.string());
    std::printf("resumed from %s after epoch %d\n", checkpoint.c_str(), trainer.epochs_done());
  }
  std::printf("training %zu policy networks on %zu episodes (%d moves each), %d threads",
              initial.sp_fps.size(), train_set.inputs.size(),
              protocol.iterations * protocol.steps * static_cast<int>(protocol.sp_fps.size()),
              threads);
  if (group.size() > 1) std::printf(" in each of %d processes", group.size());
  std::printf("\n");
  if (validation) {
    const auto greedy = [] { return std::make_unique<GreedyPolicy>(); };
    report_line("validation, greedy",
                evaluate_policy(greedy, validation->inputs, protocol, 0, threads, &group));
    std::printf("\n");
  }
  std::optional<TrainingLog> log;  // rank 0's
  if (group.writes()) log.emplace((out / "training.csv").string(), trainer.epochs_done(), o.resume);
  while (trainer.epochs_done() < o.epochs) {
    Progress progress("epoch " + std::to_string(trainer.epochs_done() + 1),
                      static_cast<int>(train_set.inputs.size()));
    std::optional<double> running;  // the reward's moving average over batches
    const EpochReport e = trainer.train_epoch(train_set.inputs, [&](const BatchReport& b, int done) {
      running = running ? 0.9 * *running + 0.1 * b.mean_reward : b.mean_reward;
      char note[64];
      std::snprintf(note, sizeof note, "  reward %+.5f", *running);
      progress.set_note(note);
      progress.advance_to(done);
    });
    progress.finish();
    std::printf("epoch %d/%d (%.0f s): ", e.epoch, o.epochs, e.seconds);
    report_line("train", e.total);
    std::ostringstream row;
    row << e.seconds << ',' << e.total.mean_reward << ',' << e.total.mean_gain
        << ',' << e.total.mean_best;
    if (validation) {
      const PolicySet now = trainer.policies();
      const auto network = [&] {
        return std::make_unique<NetworkPolicy>(now, protocol.sp_fps);
      };
      const BatchReport v =
          evaluate_policy(network, validation->inputs, protocol, 0, threads, &group);
      std::printf("; ");
      report_line("validation", v);
      row << ',' << v.mean_reward << ',' << v.mean_gain << ',' << v.mean_best;
    } else {
      row << ",,,";  // every row as wide as the header: CSV readers refuse ragged rows
    }
    std::printf("\n");
    std::fflush(stdout);  // a line per epoch in logs too
    // The log before the checkpoint: a run killed between the two repeats the epoch on
    // --resume, and TrainingLog drops the row of the epoch it repeats.
    if (!group.writes()) continue;
    log->add(e.epoch, row.str());
    trainer.save_checkpoint(checkpoint.string());
  }
  if (!group.writes()) return;
  const std::string policy_path = (out / "policy.json").string();
  save_policy_set(policy_path,
                  trainer.policies(provenance(o, setup, trainer.epochs_done(), group.size())));
  std::printf("wrote %s\n", policy_path.c_str());
}

}  // namespace shr::app
