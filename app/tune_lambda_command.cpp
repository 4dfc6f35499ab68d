// shr tune-lambda: the weights λ of the alignment score, chosen as in Section 5.
#include <algorithm>
#include <cstdio>
#include <thread>

#include "batch_errors.h"
#include "commands.h"
#include "progress.h"
#include "registration_options.h"
#include "shr/common/parallel.h"
#include "shr/data/sample_io.h"
#include "shr/evaluation/evaluation.h"
#include "shr/evaluation/lambda_selection.h"

namespace shr::app {

namespace {

// Every hypothesis of the protocol on every sample with ground truth: s1, s2, s3 and NRME.
std::vector<ImageHypotheses> collect(const RegistrationSetup& setup, PolicyKind policy,
                                     const std::string& dir, int threads,
                                     BatchErrors& errors) {
  const std::vector<std::string> entries = list_dataset(dir);
  std::vector<ImageHypotheses> images(entries.size());
  Progress progress("register " + dir, static_cast<int>(entries.size()));
  parallel_for(static_cast<int>(entries.size()), threads, [&](int i) {
    errors.attempt(entries[i], [&] {
      const Sample s = read_dataset_entry(entries[i]);
      if (!s.truth || !s.truth->pose) throw std::runtime_error("has no ground-truth pose, which NRME needs");
      const RegistrationModel model = setup.model_for(s);
      const Trace t = setup.register_sample(s, model, policy);
      const Evaluation e = evaluate(s, model, t);
      for (size_t m = 0; m < t.moves.size(); ++m) {
        const AlignmentScore& a = t.moves[m].score;
        images[i].push_back({a.s1, a.s2, a.s3, e.move_nrme[m]});
      }
    });
    progress.advance();
  });
  progress.finish();
  images.erase(std::remove_if(images.begin(), images.end(), [](const ImageHypotheses& h) { return h.empty(); }),
               images.end());  // the entries that failed
  return images;
}

void tune(const RegistrationOptions& options, const std::string& first_dir,
          const std::string& second_dir, int threads) {
  const RegistrationSetup setup = options.setup();
  BatchErrors errors;
  const std::vector<ImageHypotheses> first = collect(setup, options.policy(), first_dir, threads, errors);
  const std::vector<ImageHypotheses> second =
      second_dir.empty() ? first : collect(setup, options.policy(), second_dir, threads, errors);
  const LambdaSelection sel = select_lambda(first, second);
  const ScoreWeights& used = setup.settings().params.weights;
  std::printf("policy %s, %zu + %zu images\n", options.policies.front().c_str(),
              first.size(), second.size());
  std::printf("stage 1 (lambda2 = 0), %d images: lambda1 : lambda3 = %.3f : %.3f\n",
              sel.stage1_images, sel.stage1_lambda1, 1 - sel.stage1_lambda1);
  std::printf("stage 2, %d images: (lambda1 + lambda3) : lambda2 = %.3f : %.3f\n",
              sel.stage2_images, sel.stage2_share, 1 - sel.stage2_share);
  std::printf("lambda = %.2f %.2f %.2f   (the paper: 0.21 0.60 0.19)\n", sel.lambda1, sel.lambda2,
              sel.lambda3);
  std::printf("mean NDCG of the hypotheses' order by score, on stage 2's images:\n");
  std::printf("  selected  %.2f %.2f %.2f: %.4f\n", sel.lambda1, sel.lambda2, sel.lambda3,
              mean_ndcg(second, sel.lambda1, sel.lambda2, sel.lambda3));
  std::printf("  this run's %.2f %.2f %.2f: %.4f\n", used.lambda1, used.lambda2, used.lambda3,
              mean_ndcg(second, used.lambda1, used.lambda2, used.lambda3));
  std::printf("use it: --lambda %.2f %.2f %.2f\n", sel.lambda1, sel.lambda2, sel.lambda3);
  errors.check(first.size() + (second_dir.empty() ? 0 : second.size()) + static_cast<size_t>(errors.count()),
               "samples");
}

}  // namespace

void add_tune_lambda_command(CLI::App& cli) {
  auto options = std::make_shared<RegistrationOptions>();
  auto first = std::make_shared<std::string>();
  auto second = std::make_shared<std::string>();
  auto threads =
      std::make_shared<int>(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  CLI::App* c = cli.add_subcommand(
      "tune-lambda",
      "Choose the score weights lambda as in Section 5: register every sample, keep each "
      "hypothesis's s1, s2, s3 and NRME, line-search lambda1:lambda3 (lambda2 = 0) and then "
      "(lambda1 + lambda3):lambda2 over [0:0.01:1] for the best NDCG order by NRME");
  c->add_option("DATASET", *first, "Samples with ground truth for stage 1 (the paper: validation)")
      ->required();
  c->add_option("--second", *second,
                "Samples for stage 2 (the paper: the training set; default: DATASET)");
  c->add_option("--threads", *threads, "Samples registered at once")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  add_registration_options(*c, *options);
  c->callback([options, first, second, threads] {
    tune(*options, *first, *second, *threads);
  });
}

}  // namespace shr::app
