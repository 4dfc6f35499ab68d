// shr train-policy: the recurrent policy networks trained with REINFORCE (Section 3.4).
#include "commands.h"
#include "learning.h"

namespace shr::app {

void add_train_policy_command(CLI::App& cli) {
  auto o = std::make_shared<TrainPolicyOptions>();
  ReinforceParams& r = o->reinforce;
  CLI::App* c = cli.add_subcommand(
      "train-policy",
      "Train one recurrent policy network per SensiblePoint with REINFORCE on the alignment "
      "score (episodes: whole registrations; data: datasets in the sample format and/or "
      "synthetic faces); checkpoints every epoch into OUT/checkpoint, the result in "
      "OUT/policy.json");
  c->add_option("--out", o->out, "Folder for the networks, checkpoints and training.csv")
      ->required();
  c->add_option("--data", o->data, "Training dataset folder(s) in the sample format");
  c->add_option("--synthetic", o->synthetic, "Synthetic training faces generated in memory")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  c->add_option("--occlusion", o->occlusion, "Occlusion levels of the synthetic faces")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  c->add_option("--synth-seed", o->synth_seed, "Seed of the synthetic faces")->capture_default_str();
  c->add_option("--synth-model", o->synth_model, "Face model of the synthetic faces")
      ->capture_default_str();
  c->add_option("--validation", o->validation,
                "Held-out dataset: the networks' score on it after every epoch, against greedy");
  c->add_option("--validation-count", o->validation_count,
                "Held-out synthetic faces instead (another seed), when no --validation")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  c->add_option("--epochs", o->epochs, "Passes over the training episodes (the paper: 3)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  c->add_option("--batch", r.batch, "Episodes per update")->check(CLI::Range(1, 4096))->capture_default_str();
  c->add_option("--lr", r.learning_rate, "Adam's learning rate")
      ->check(CLI::Range(1e-7f, 1.0f))
      ->capture_default_str();
  c->add_option("--clip", r.clip_norm, "Gradient norm clip per network")
      ->check(CLI::Range(1e-6f, 1e6f))
      ->capture_default_str();
  c->add_option("--discount", r.discount, "Discount of the reward-to-go within a run")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  c->add_option("--reward", o->reward,
                 "paper: r = s - s0 (Section 3.4); best: the rise above the run's best so far")
      ->check(CLI::IsMember({"paper", "best"}))
      ->capture_default_str();
  c->add_option("--baseline", o->baseline,
                 "Variance reduction: previous (the rise over the score before the move, then the "
                 "per-step mean), step-mean (the per-step mean over the batch) or none")
      ->check(CLI::IsMember({"previous", "step-mean", "none"}))
      ->capture_default_str();
  c->add_option("--entropy", r.entropy, "Entropy bonus weight")
      ->check(CLI::Range(0.0f, 10.0f))
      ->capture_default_str();
  c->add_option("--lookahead", r.lookahead,
                 "Weight of the look-ahead term (scores the four moves of each training step; "
                 "0: plain REINFORCE)")
      ->check(CLI::Range(0.0f, 100.0f))
      ->capture_default_str();
  c->add_option("--threads", r.threads, "Threads for rollouts and libtorch")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  c->add_option("--init", o->init, "Start from these networks (a policy.json) instead of random");
  c->add_flag("--resume", o->resume, "Continue from OUT/checkpoint");
  add_distributed_options(*c, o->distributed);
  add_registration_options(*c, o->registration);
  c->remove_option(c->get_option("--policy"));
  c->remove_option(c->get_option("--policy-file"));
  c->remove_option(c->get_option("--policy-mode"));
  c->get_option("--seed")->description(
      "Seed of the initial weights, the episode order and the sampled actions");
  c->callback([o] { learning().train_policy(*o); });
}

}  // namespace shr::app
