// shr train-visibility DATASET --out FILE: the visibility classifier (Section 3.2).
#include <cstdio>

#include "commands.h"
#include "dataset_loading.h"
#include "shr/registration/visibility.h"

namespace shr::app {

void add_train_visibility_command(CLI::App& cli) {
  struct Options {
    std::vector<std::string> datasets;
    std::string out;
    float test_fraction = 0.2f;
  };
  auto o = std::make_shared<Options>();
  CLI::App* c = cli.add_subcommand(
      "train-visibility",
      "Train the visibility classifier (f1, f2, maximum likelihood, per-FP zeta) on a dataset "
      "with maps and visibility ground truth; report its accuracy on a held-out split");
  c->add_option("DATASET", o->datasets, "Dataset folders")->required();
  c->add_option("--out", o->out, "Model file to write (JSON)")->required();
  c->add_option("--test-fraction", o->test_fraction, "The last fraction of samples held out")
      ->check(CLI::Range(0.0f, 0.9f))
      ->capture_default_str();
  c->callback([o] {
    std::vector<Sample> samples;
    for (const std::string& d : o->datasets)
      for (Sample& s : load_dataset(d)) samples.push_back(std::move(s));
    VisibilityReport r;
    const VisibilityModel m = train_visibility(samples, o->test_fraction, &r);
    save_visibility_model(m, o->out);
    std::printf("t2 = %.2f\n", m.t2);
    std::printf("training: %d maps, accuracy %.3f\n", r.training_maps, r.training_accuracy);
    std::printf(
        "held out: %d maps, accuracy %.3f (plain ML classifier %.3f; %.1f%% occluded, chance "
        "%.3f)\n",
        r.test_maps, r.test_accuracy, r.test_accuracy_ml, 100 * r.occluded_fraction,
        std::max(r.occluded_fraction, 1 - r.occluded_fraction));
    std::printf("wrote %s\n", o->out.c_str());
  });
}

}  // namespace shr::app
