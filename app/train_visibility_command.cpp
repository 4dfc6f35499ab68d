// shr train-visibility DATASET --out FILE: the visibility classifier (Section 3.2). Each
// sample is observed as it is read (visibility.h's observations, a few KB, not its maps), so a
// dataset need not fit in memory; with --shard I/N --observations FILE a job observes shard I
// alone, and --merge FILE... fits on every shard's observations what one run fits.
#include <cstdio>
#include <optional>

#include "batch_errors.h"
#include "commands.h"
#include "percent.h"
#include "progress.h"
#include "shard_option.h"
#include "visibility_observations.h"
#include "shr/common/tool_provenance.h"
#include "shr/data/sample_io.h"
#include "shr/model/landmark_layout.h"
#include "shr/registration/registration_setup.h"
#include "shr/registration/visibility.h"

namespace shr::app {

namespace {

void print_report(const VisibilityModel& m, const VisibilityReport& r) {
  std::printf("t2 = %.2f\n", m.t2);
  std::printf("training: %d maps, accuracy %.3f\n", r.training_maps, r.training_accuracy);
  std::printf(
      "held out: %d maps, accuracy %.3f (plain ML classifier %.3f; %.1f%% occluded, chance "
      "%.3f)\n",
      r.test_maps, r.test_accuracy, r.test_accuracy_ml, 100 * r.occluded_fraction,
      std::max(r.occluded_fraction, 1 - r.occluded_fraction));
  for (auto [what, e] : {std::pair{"training", r.training_errors}, std::pair{"held out", r.test_errors}}) {
    std::printf("%s, the FPs' mean NME: FP-net %.4f; replaced by the model where judged "
                "occluded %.4f (zeta = 1: %.4f), where truly occluded %.4f\n",
                what, e.fp_net, e.replaced, e.replaced_ml, e.oracle);
  }
  std::printf("\n%-3s %-16s %8s %9s %9s %9s\n", "FP", "name", "zeta", "occluded", "precision",
              "recall");
  for (int k = 0; k < kNumFPs; ++k) {
    const OcclusionDecisions& d = r.test_decisions[k];
    std::printf("%-3d %-16s %8.3f %9d %9s %9s\n", k, std::string(fp_layout()[k].name).c_str(), m.zeta[k],
                d.true_positive + d.false_negative, percent(d.precision()).c_str(),
                percent(d.recall()).c_str());
  }
}

struct Options {
  std::vector<std::string> datasets, merge;
  std::string out, observations;
  VisibilityTraining training;
  RegistrationSettings registration;
  std::optional<Shard> shard;
};

// The entries of the datasets, one listing after the other, that `shard` takes, observed as
// they are read; a bad entry is named and counted in `errors`.
ObservationShard observe(const Options& o, BatchErrors& errors) {
  std::vector<std::string> entries;
  for (const std::string& d : o.datasets)
    for (const std::string& e : list_dataset(d)) entries.push_back(e);
  ObservationShard out;
  out.shard = o.shard.value_or(Shard{});
  out.entries = static_cast<int>(entries.size());
  out.run = {{"datasets", o.datasets}, {"model", o.registration.model},
             {"generic", o.registration.generic}, {"tool", tool_provenance()}};
  const RegistrationSetup setup(o.registration, {});
  VisibilityTraining training = o.training;
  training.model_fps = [&setup](const Sample& s) { return setup.model_for(s).fps; };
  const std::vector<int> places = entries_of(entries, o.shard, 1);
  Progress progress("observe", static_cast<int>(places.size()));
  for (int place : places) {
    errors.attempt(entries[place], [&] {
      const Sample s = read_dataset_entry(entries[place]);
      out.samples.push_back({place, observe_visibility(s, training)});
    });
    progress.advance();
  }
  progress.finish();
  return out;
}

void fit_and_write(const Options& o, const std::vector<ObservedSample>& samples) {
  std::vector<std::vector<VisibilityObservation>> observed;
  for (const ObservedSample& s : samples) observed.push_back(s.observations);
  VisibilityTraining training = o.training;
  training.zeta_max = 1.0f / training.zeta_min;
  VisibilityReport r;
  const VisibilityModel m = fit_visibility(observed, training, &r);
  save_visibility_model(m, o.out);
  print_report(m, r);
  std::printf("wrote %s\n", o.out.c_str());
}

void run(const Options& o) {
  if (!o.merge.empty()) {
    if (!o.datasets.empty() || o.shard)
      throw CLI::ValidationError("--merge", "takes the shards' observations in place of DATASET and --shard");
    if (o.out.empty()) throw CLI::ValidationError("--merge", "needs --out");
    fit_and_write(o, merge_observation_shards(o.merge));
    return;
  }
  if (o.datasets.empty()) throw CLI::ValidationError("DATASET", "is required (or --merge)");
  if (o.shard.has_value() != !o.observations.empty())
    throw CLI::ValidationError("--shard", "and --observations go together");
  if (!o.shard && o.out.empty()) throw CLI::ValidationError("--out", "is required");
  BatchErrors errors;
  const ObservationShard observed = observe(o, errors);
  if (o.shard) {
    write_observation_shard(o.observations, observed);
    std::printf("shard %s: %zu of the %d entries observed; wrote %s\n", shard_text(*o.shard).c_str(),
                observed.samples.size(), observed.entries, o.observations.c_str());
  } else {
    fit_and_write(o, observed.samples);
  }
  errors.check(observed.samples.size() + static_cast<size_t>(errors.count()), "samples");
}

}  // namespace

void add_train_visibility_command(CLI::App& cli) {
  auto o = std::make_shared<Options>();
  CLI::App* c = cli.add_subcommand(
      "train-visibility",
      "Train the visibility classifier (f1, f2, maximum likelihood, per-FP zeta chosen to "
      "minimise FP-net+SHR's error on the training maps) on a dataset with maps and visibility "
      "ground truth; report its accuracy, and each FP's precision and recall of 'occluded', on "
      "a held-out split. On a cluster: each job DATASET --shard I/N --observations FILE, then "
      "--merge FILE... --out MODEL fits what one run fits");
  c->add_option("DATASET", o->datasets, "Dataset folders");
  c->add_option("--out", o->out, "Model file to write (JSON)");
  add_shard_option(*c, o->shard,
                   "Observe only the entries of shard I of N (0 <= I < N; by the FNV-1a hash of "
                   "the sample id) and write them to --observations, without fitting");
  c->add_option("--observations", o->observations, "With --shard: the shard's observations file (JSON, and an .npy beside it)");
  c->add_option("--merge", o->merge, "Every shard's --observations file: fit on them all, in place of DATASET")
      ->check(CLI::ExistingFile);
  c->add_option("--test-fraction", o->training.test_fraction, "The last fraction of samples held out")
      ->check(CLI::Range(0.0f, 0.9f))
      ->capture_default_str();
  c->add_option("--zeta-range", o->training.zeta_min, "zeta's lower bound; the upper is its inverse")
      ->check(CLI::Range(1e-3f, 1.0f))
      ->capture_default_str();
  c->add_option("--model", o->registration.model,
                "Face model whose projection replaces an FP judged occluded (default: the one "
                "each sample names)");
  c->add_flag("--generic", o->registration.generic, "The model's mean shape even when a sample knows its own");
  c->callback([o] { run(*o); });
}

}  // namespace shr::app
