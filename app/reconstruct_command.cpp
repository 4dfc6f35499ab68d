// shr reconstruct DATASET... --model FILE --out DIR: a personalised model for every entry with
// ground-truth landmarks (300-W photos, say; the paper's iBUG-135 protocol, Fig. 7). The
// model's pose, identity and expression are fitted to the 19 FPs and 21 NFPs
// (shape_fitting.h) and written as the sample's truth, so that `shr register` registers the
// photo in its reconstructed shape and scores it by NRME, which needs a 3D truth.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "command_line.h"
#include "commands.h"
#include "detector_input.h"
#include "progress.h"
#include "shr/common/json_file.h"
#include "shr/common/parallel.h"
#include "shr/common/tool_provenance.h"
#include "shr/data/dataset_folder.h"
#include "shr/data/sample_io.h"
#include "shr/evaluation/metrics.h"
#include "shr/model/face_model_io.h"
#include "shr/model/projected_model.h"
#include "shr/model/shape_fitting.h"

namespace shr::app {

namespace {

namespace fs = std::filesystem;

struct Options {
  std::vector<std::string> datasets;
  std::string model, out;
  ShapeFitSettings fit;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  SplitOptions split;
};

// Every FP and NFP, the chin and nose tip once (NFPs 8 and 20 are FPs too), as NRME counts them.
LandmarkTargets targets_of(const GroundTruth& t) {
  Eigen::VectorXf nfp_weights = Eigen::VectorXf::Ones(kNumNFPs);
  nfp_weights[8] = nfp_weights[20] = 0;
  return {t.fps, t.nfps, {}, nfp_weights};
}

// Which landmarks the fitted face hides from the camera (the synthetic world's rule); the
// external occlusion stays as the entry had it.
template <int N>
Visibility<N> with_self_occlusion(const std::optional<Visibility<N>>& given,
                                  const std::array<bool, N>& self) {
  Visibility<N> v = given.value_or(Visibility<N>{});
  v.self_occluded = self;
  return v;
}

// Fits the model to the sample's landmarks and makes the fit its truth; returns the
// reprojection error (the NRME of the fitted pose: over ω, 38 landmarks).
float reconstruct(Sample& s, const FaceModel& model, const std::string& model_ref,
                  const ShapeFitSettings& settings) {
  GroundTruth& t = *s.truth;
  const ShapeFit fit = fit_shape(model, targets_of(t), settings);
  const Eigen::Vector3f angles = fit.pose.angles();
  t.pose = PoseTruth{fit.pose, angles[0], angles[1], angles[2]};
  t.identity = fit.identity;
  t.expression = fit.expression;
  t.model = model_ref;
  RenderOptions render_options;
  render_options.size = s.image.size();
  const RenderedFace render =
      render_face(fit.vertices, model.triangles, model.color, fit.pose, render_options);
  const ProjectedModel seen = project_model(model, fit.vertices, fit.pose, &render);
  t.fp_visibility = with_self_occlusion<kNumFPs>(t.fp_visibility, seen.fp_self_occluded);
  t.nfp_visibility = with_self_occlusion<kNumNFPs>(t.nfp_visibility, seen.nfp_self_occluded);
  return nrme(RegistrationModel(model, fit.vertices), fit.pose, t, s.omega());
}

// Mean, median, 90th percentile (nearest rank) and maximum; the sample with the maximum.
nlohmann::json distribution(const std::vector<float>& errors, const std::vector<std::string>& ids) {
  std::vector<float> sorted = errors;
  std::sort(sorted.begin(), sorted.end());
  const auto rank = [&](double q) {
    const auto r = static_cast<size_t>(std::ceil(q * sorted.size()));
    return sorted[std::clamp<size_t>(r, 1, sorted.size()) - 1];
  };
  double sum = 0;
  for (float e : errors) sum += e;
  const size_t worst = std::max_element(errors.begin(), errors.end()) - errors.begin();
  return {{"samples", errors.size()}, {"mean", sum / errors.size()}, {"median", rank(0.5)},
          {"p90", rank(0.9)},         {"max", sorted.back()},        {"max_sample", ids[worst]}};
}

nlohmann::json settings_json(const ShapeFitSettings& s) {
  return {{"iterations", s.iterations},
          {"identity_regulariser", s.identity_regulariser},
          {"expression_regulariser", s.expression_regulariser}};
}

// The reference GroundTruth::model keeps: a path that loads from any working directory.
std::string model_reference(const std::string& model) {
  return model == "default" ? model : fs::absolute(model).lexically_normal().string();
}

void check_unique_ids(const std::vector<std::string>& entries) {
  std::set<std::string> ids;
  for (const std::string& e : entries) {
    if (!ids.insert(fs::path(e).stem().string()).second) {
      throw std::runtime_error(e + ": another entry has the id '" + fs::path(e).stem().string() +
                               "'; reconstruct the datasets into separate folders");
    }
  }
}

void run(const Options& o) {
  const std::string model_ref = model_reference(o.model);
  const FaceModel model = load_face_model(model_ref);
  const std::vector<std::string> entries = entries_in_split(o.datasets, o.split);
  check_unique_ids(entries);
  check_dataset_output_folder("--out", o.out);
  fs::create_directories(o.out);

  const int n = static_cast<int>(entries.size());
  std::vector<float> errors(n, -1.0f);
  std::vector<std::string> ids(n);
  std::atomic<int> skipped{0};
  Progress progress("reconstruct", n);
  parallel_for(n, o.threads, [&](int i) {
    Sample s = read_dataset_entry(entries[i]);
    if (!s.truth) {
      ++skipped;
    } else {
      try {
        errors[i] = reconstruct(s, model, model_ref, o.fit);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(entries[i] + ": " + e.what());
      }
      ids[i] = s.id;
      s.provenance = nlohmann::json{{"made_by", "shr reconstruct"},
                                    {"from", entries[i]},
                                    {"model", model_ref},
                                    {"fit", settings_json(o.fit)},
                                    {"reprojection_error", errors[i]},
                                    {"command", command_line()}}
                         .dump();
      write_sample(o.out, s);
    }
    progress.advance();
  });
  progress.finish();

  std::vector<float> done;
  std::vector<std::string> done_ids;
  for (int i = 0; i < n; ++i) {
    if (errors[i] >= 0) done.push_back(errors[i]), done_ids.push_back(ids[i]);
  }
  std::printf("reconstructed %zu samples into %s", done.size(), o.out.c_str());
  if (skipped) std::printf(" (%d entries without landmarks skipped)", skipped.load());
  std::printf("\n");
  if (done.empty()) return;
  const nlohmann::json d = distribution(done, done_ids);
  std::printf("reprojection error over omega (38 landmarks): mean %.4f  median %.4f  90th %.4f  "
              "max %.4f (%s)\n",
              d["mean"].get<double>(), d["median"].get<double>(), d["p90"].get<double>(),
              d["max"].get<double>(), d["max_sample"].get<std::string>().c_str());
  const nlohmann::json doc = {{"format", "shr-dataset"},
                              {"version", kSampleFormatVersion},
                              {"generator", "shr reconstruct"},
                              {"tool", tool_provenance()},
                              {"from", o.datasets},
                              {"count", done.size()},
                              {"skipped", skipped.load()},
                              {"model", model_ref},
                              {"model_name", model.name},
                              {"fit", settings_json(o.fit)},
                              {"reprojection_error", d},
                              {"command", command_line()}};
  write_json_file((fs::path(o.out) / "dataset.json").string(), doc, 1);
}

}  // namespace

void add_reconstruct_command(CLI::App& cli) {
  auto o = std::make_shared<Options>();
  CLI::App* c = cli.add_subcommand(
      "reconstruct",
      "Fit a face model's pose, identity and expression to the ground-truth landmarks (19 FPs, "
      "21 NFPs, contour by landmark marching) of every entry of the datasets, and write each "
      "entry with the fit as its 3D truth (pose, coefficients, model; self-occlusion from the "
      "fitted face), so that shr register reports NRME on real photos. Entries without "
      "landmarks are skipped. Prints the reprojection error over omega and writes it to "
      "OUT/dataset.json");
  c->add_option("DATASET", o->datasets,
                "Dataset folders (the sample format, or 300-W .pts files) or entries")
      ->required();
  c->add_option("--model", o->model,
                "Face model with identity and expression bases (a BFM2017/2019 .h5, a BFM2009 "
                ".mat; its landmark table the one beside it); 'default' or a mesh gets the pose "
                "alone")
      ->required();
  c->add_option("--out", o->out, "Folder to write the samples and dataset.json to")->required();
  c->add_option("--iterations", o->fit.iterations,
                "Rounds of pose, contour, identity and expression fitting")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  c->add_option("--identity-regulariser", o->fit.identity_regulariser,
                "lambda_id: the prior's weight on the identity coefficients (mm^2 of landmark "
                "error variance; larger stays nearer the mean shape)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->add_option("--expression-regulariser", o->fit.expression_regulariser,
                "lambda_exp: the same for the expression coefficients")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->add_option("--threads", o->threads, "Worker threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  add_split_options(*c, o->split);
  c->callback([o] { run(*o); });
}

}  // namespace shr::app
