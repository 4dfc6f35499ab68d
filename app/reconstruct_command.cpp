// shr reconstruct DATASET... --model FILE --out DIR: a personalised model for every entry with
// ground-truth landmarks (300-W photos, say; the paper's iBUG-135 protocol, Fig. 7). The
// model's pose, identity and expression are fitted to the 19 FPs and 21 NFPs
// (shape_fitting.h) and written as the sample's truth, so that `shr register` registers the
// photo in its reconstructed shape and scores it by NRME, which needs a 3D truth.
// With --shard I/N a job reconstructs shard I's entries and writes OUT/shards/I-of-N.json; the
// job that completes the set writes OUT/dataset.json, the one a single run writes.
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
#include "output_folder.h"
#include "progress.h"
#include "shard_option.h"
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
  std::optional<Shard> shard;
};

// What a run reconstructed: each sample's place in the listing, id and reprojection error.
struct Reconstructed {
  std::vector<int> places;
  std::vector<std::string> ids;
  std::vector<float> errors;
  int skipped = 0;  // entries without landmarks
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

void print_summary(const Reconstructed& r, const std::string& out) {
  std::printf("reconstructed %zu samples into %s", r.errors.size(), out.c_str());
  if (r.skipped) std::printf(" (%d entries without landmarks skipped)", r.skipped);
  std::printf("\n");
  if (r.errors.empty()) return;
  const nlohmann::json d = distribution(r.errors, r.ids);
  std::printf("reprojection error over omega (38 landmarks): mean %.4f  median %.4f  90th %.4f  "
              "max %.4f (%s)\n",
              d["mean"].get<double>(), d["median"].get<double>(), d["p90"].get<double>(),
              d["max"].get<double>(), d["max_sample"].get<std::string>().c_str());
}

// What OUT/dataset.json says before the run's figures: the same from every shard.
nlohmann::json dataset_header(const nlohmann::json& settings) {
  return {{"format", "shr-dataset"},        {"version", kSampleFormatVersion},
          {"generator", "shr reconstruct"}, {"tool", tool_provenance()},
          {"from", settings["from"]},       {"model", settings["model"]},
          {"model_name", settings["model_name"]}, {"fit", settings["fit"]},
          {"options", settings["options"]}};
}

// OUT/dataset.json but its command (or, of a sharded run, commands).
nlohmann::json dataset_document(const Reconstructed& r, const nlohmann::json& settings) {
  nlohmann::json doc = dataset_header(settings);
  doc["count"] = r.errors.size();
  doc["skipped"] = r.skipped;
  doc["reprojection_error"] = distribution(r.errors, r.ids);
  return doc;
}

fs::path shard_path(const std::string& out, const Shard& shard) {
  return fs::path(out) / "shards" /
         (std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".json");
}

void write_shard(const Options& o, const Reconstructed& r, const nlohmann::json& settings) {
  nlohmann::json samples = nlohmann::json::array();
  for (size_t k = 0; k < r.errors.size(); ++k) samples.push_back({r.places[k], r.ids[k], r.errors[k]});
  const nlohmann::json doc = {{"format", "shr-reconstruct-shard"}, {"version", 1},
                              {"shard", shard_text(*o.shard)},     {"settings", settings},
                              {"tool", tool_provenance()},         {"samples", samples},
                              {"skipped", r.skipped},              {"command", command_line()}};
  fs::create_directories(shard_path(o.out, *o.shard).parent_path());
  write_json_file(shard_path(o.out, *o.shard).string(), doc, 1);
}

// Once every shard's file is there (the last job to finish sees them all), OUT/dataset.json
// from them: the samples in the listing's order, as one run orders them, and the shards'
// commands. Jobs that finish at once write the same bytes.
void gather_shards(const Options& o, const nlohmann::json& settings) {
  std::vector<std::pair<int, std::pair<std::string, float>>> samples;  // place, (id, error)
  Reconstructed all;
  nlohmann::json commands = nlohmann::json::array();
  for (int i = 0; i < o.shard->count; ++i) {
    const fs::path path = shard_path(o.out, {i, o.shard->count});
    if (!fs::exists(path)) {
      std::printf("shard %s written; OUT/dataset.json waits for the other shards\n",
                  shard_text(*o.shard).c_str());
      return;
    }
    const JsonDocument doc = read_json_file(path.string(), "a shard of shr reconstruct");
    const JsonValue root = doc.root();
    check_format(root, "shr-reconstruct-shard", 1);
    if (root.at("settings").raw() != settings || root.at("tool").raw() != tool_provenance())
      root.fail("is not a shard of this run (other datasets, model, fit or build); give each "
                "run its own --out");
    for (const JsonValue& sample : root.at("samples").elements()) {
      const std::vector<JsonValue> v = sample.elements(3);
      samples.push_back({v[0].integer(), {v[1].text(), v[2].real()}});
    }
    all.skipped += root.at("skipped").integer();
    commands.push_back(root.at("command").text());
  }
  std::sort(samples.begin(), samples.end());
  for (const auto& [place, sample] : samples)
    all.places.push_back(place), all.ids.push_back(sample.first), all.errors.push_back(sample.second);
  std::printf("all %d shards: ", o.shard->count);
  print_summary(all, o.out);
  if (all.errors.empty()) return;
  nlohmann::json doc = dataset_document(all, settings);
  doc["commands"] = commands;
  write_json_file((fs::path(o.out) / "dataset.json").string(), doc, 1);
}

void run(const Options& o, const CLI::App& command) {
  const std::string model_ref = model_reference(o.model);
  const FaceModel model = load_face_model(model_ref);
  const std::vector<std::string> all = entries_in_split(o.datasets, o.split);
  check_unique_ids(all);
  const std::vector<int> places = entries_of(all, o.shard, o.threads);
  if (o.shard)
    std::printf("shard %s: %zu of the datasets' %zu entries\n", shard_text(*o.shard).c_str(),
                places.size(), all.size());
  auto lock = lock_output_folder("--out", o.out, command);
  check_dataset_output_folder("--out", o.out);
  const nlohmann::json settings = {{"from", o.datasets}, {"model", model_ref}, {"model_name", model.name},
                                   {"fit", settings_json(o.fit)}, {"options", recorded_options(command)}};
  // The folder is a dataset from the start, so that the jobs of a sharded run that start later
  // write into it too (check_dataset_output_folder); the run's end writes the whole document.
  const fs::path document = fs::path(o.out) / "dataset.json";
  if (!fs::exists(document)) write_json_file(document.string(), dataset_header(settings), 1);

  const int n = static_cast<int>(places.size());
  std::vector<float> errors(n, -1.0f);
  std::vector<std::string> ids(n);
  std::atomic<int> skipped{0};
  Progress progress("reconstruct", n);
  parallel_for(n, o.threads, [&](int i) {
    const std::string& entry = all[places[i]];
    Sample s = read_dataset_entry(entry);
    if (!s.truth) {
      ++skipped;
    } else {
      try {
        errors[i] = reconstruct(s, model, model_ref, o.fit);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(entry + ": " + e.what());
      }
      ids[i] = s.id;
      s.provenance = nlohmann::json{{"made_by", "shr reconstruct"},
                                    {"from", entry},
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

  Reconstructed done;
  for (int k = 0; k < n; ++k)
    if (errors[k] >= 0)
      done.places.push_back(places[k]), done.ids.push_back(ids[k]), done.errors.push_back(errors[k]);
  done.skipped = skipped.load();
  print_summary(done, o.out);
  if (!o.shard) {
    if (done.errors.empty()) return;
    nlohmann::json doc = dataset_document(done, settings);
    doc["command"] = command_line();
    write_json_file((fs::path(o.out) / "dataset.json").string(), doc, 1);
    return;
  }
  write_shard(o, done, settings);
  gather_shards(o, settings);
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
  add_shard_option(*c, o->shard,
                   "Only the entries of shard I of N (0 <= I < N; by the FNV-1a hash of the "
                   "sample id) and OUT/shards/I-of-N.json; the job that completes the set writes "
                   "OUT/dataset.json, as one run does (its 'commands' the shards')");
  c->callback([o, c] { run(*o, *c); });
}

}  // namespace shr::app
