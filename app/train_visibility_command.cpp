// shr train-visibility DATASET --out FILE: the visibility classifier (Section 3.2).
#include <cstdio>

#include "commands.h"
#include "dataset_loading.h"
#include "percent.h"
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

}  // namespace

void add_train_visibility_command(CLI::App& cli) {
  struct Options {
    std::vector<std::string> datasets;
    std::string out;
    VisibilityTraining training;
    RegistrationSettings registration;
  };
  auto o = std::make_shared<Options>();
  CLI::App* c = cli.add_subcommand(
      "train-visibility",
      "Train the visibility classifier (f1, f2, maximum likelihood, per-FP zeta chosen to "
      "minimise FP-net+SHR's error on the training maps) on a dataset with maps and visibility "
      "ground truth; report its accuracy, and each FP's precision and recall of 'occluded', on "
      "a held-out split");
  c->add_option("DATASET", o->datasets, "Dataset folders")->required();
  c->add_option("--out", o->out, "Model file to write (JSON)")->required();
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
  c->callback([o] {
    std::vector<Sample> samples;
    BatchErrors errors;
    for (const std::string& d : o->datasets)
      for (Sample& s : load_dataset(d, errors)) samples.push_back(std::move(s));
    const RegistrationSetup setup(o->registration, {});
    VisibilityTraining training = o->training;
    training.zeta_max = 1.0f / training.zeta_min;
    training.model_fps = [&setup](const Sample& s) { return setup.model_for(s).fps; };
    VisibilityReport r;
    const VisibilityModel m = train_visibility(samples, training, &r);
    save_visibility_model(m, o->out);
    print_report(m, r);
    std::printf("wrote %s\n", o->out.c_str());
    errors.check(samples.size() + static_cast<size_t>(errors.count()), "samples");
  });
}

}  // namespace shr::app
