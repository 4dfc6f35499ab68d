// shr synth: write a synthetic dataset in the sample format.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <thread>

#include "commands.h"
#include "model_options.h"
#include "output_folder.h"
#include "progress.h"
#include "shr/common/json_file.h"
#include "shr/common/parallel.h"
#include "shr/common/tool_provenance.h"
#include "shr/data/dataset_folder.h"
#include "shr/data/sample_io.h"
#include "shr/model/face_model_io.h"
#include "shr/synthetic/synthetic_world.h"

namespace shr::app {

namespace {

namespace fs = std::filesystem;

struct SynthOptions {
  ModelOptions model;
  int count = 100;
  std::string out;
  uint64_t seed = 1;
  int first = 0;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool overwrite = false;
  std::string distribution = "uniform";
  std::string detector;      // a JSON file of detector parameters
  std::vector<float> fixed;  // yaw pitch roll
  int image = 256, maps = kDefaultMapSize;
  SynthConfig config;
};

void write_dataset_document(const SynthOptions& o, const FaceModel& model, const CLI::App& command) {
  const nlohmann::json doc = {{"format", "shr-dataset"},
                              {"version", kSampleFormatVersion},
                              {"generator", "shr synth"},
                              {"tool", tool_provenance()},
                              {"count", o.count},
                              {"first_index", o.first},
                              {"seed", o.seed},
                              {"model", o.model.model},
                              {"model_name", model.name},
                              {"config", nlohmann::json::parse(config_json(o.config))},
                              {"options", recorded_options(command)}};
  write_json_file((fs::path(o.out) / "dataset.json").string(), doc, 1);
}

// Whether `dir` holds a dataset that shr synth made (its dataset.json says so).
bool is_synth_dataset(const fs::path& dir) {
  std::ifstream in(dir / "dataset.json");
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
  return doc.is_object() && doc.value("format", "") == "shr-dataset" &&
         doc.value("generator", "") == "shr synth";
}

// synth writes into an empty (or missing) folder, or into a dataset of its own: there with
// --overwrite only when it holds samples. Never over a user's other files.
void check_output_folder(const std::string& out, bool overwrite) {
  if (is_fresh_output_folder("--out", out)) return;
  if (!is_synth_dataset(out))
    throw std::runtime_error("--out " + out +
                             ": holds files that are not a dataset shr synth made (no shr synth "
                             "dataset.json); choose an empty folder");
  if (!overwrite && !sample_entries(out).empty())
    throw std::runtime_error("--out " + out + ": holds samples already; pass --overwrite to replace them");
}

void synth(SynthOptions o, const CLI::App& command) {
  o.config.image = {o.image, o.image};
  o.config.maps = {o.maps, o.maps};
  o.config.pose.kind =
      o.distribution == "normal" ? PoseDistribution::Kind::Normal : PoseDistribution::Kind::Uniform;
  if (!o.fixed.empty()) o.config.pose.fixed = Eigen::Vector3f(o.fixed[0], o.fixed[1], o.fixed[2]);
  if (!o.detector.empty()) {
    std::ifstream in(o.detector);
    if (!in) throw std::runtime_error(o.detector + ": cannot open");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    apply_detector_json(o.config.detector, text, o.detector);
  }
  validate(o.config);
  if (o.first > std::numeric_limits<int>::max() - (o.count - 1))  // the last index must not wrap
    throw CLI::ValidationError("--first", std::to_string(o.first) + " with --count " + std::to_string(o.count) +
                                              ": the last sample's index would pass 2147483647");
  // Its own check below refuses any samples without --overwrite, whoever's run made them.
  const auto lock = lock_output_folder("--out", o.out, command, /*replacing=*/true);
  check_output_folder(o.out, o.overwrite);
  const FaceModel model = load_face_model(o.model.model, o.model.landmarks);
  o.config = for_model(o.config, model);
  if (!o.config.pose.fixed) std::printf("yaw drawn in +-%.0f degrees\n", *o.config.pose.yaw_max);
  write_dataset_document(o, model, command);

  Progress progress("synth", o.count);
  std::vector<std::string> written(static_cast<size_t>(o.count));
  parallel_for(o.count, o.threads, [&](int i) {
    written[i] = write_sample(o.out, synthesize(model, o.model.model, o.config, o.seed, o.first + i));
    progress.advance();
  });
  progress.finish();
  std::printf("wrote %d samples to %s\n", o.count, o.out.c_str());
  // --overwrite: the old samples it did not rewrite would otherwise mix with the new dataset.
  if (const int removed = remove_entries_except(o.out, {written.begin(), written.end()}))
    std::printf("removed %d samples of the old dataset\n", removed);
}

}  // namespace

void add_synth_command(CLI::App& cli) {
  auto o = std::make_shared<SynthOptions>();
  SynthConfig& c = o->config;
  CLI::App* s = cli.add_subcommand(
      "synth",
      "Write a synthetic dataset: faces of a model at random poses and shapes, occluded by "
      "patches, with simulated FP-net / NFP-net confidence maps and full ground truth");
  s->add_option("--out", o->out, "Dataset folder to write (created if missing)")->required();
  s->add_option("--count", o->count, "Number of samples")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  s->add_option("--seed", o->seed, "Random seed: the same seed gives the same samples")
      ->capture_default_str();
  s->add_option("--first", o->first, "Index of the first sample (ids and random streams)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  s->add_option("--occlusion", c.occlusion_levels,
                "Occluded fraction of the face ROI; several values: each sample draws one "
                "(the paper: 0.01 0.04 0.09 0.16 0.25)")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  s->add_option("--occluders", c.occluders, "Patches per occluded sample (sharing the area)")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  s->add_option("--occluder-aspect", c.occluder_aspect_max,
                "Largest patch aspect ratio (1: squares)")
      ->check(CLI::Range(1.0f, 10.0f))
      ->capture_default_str();
  add_model_options(*s, o->model);
  s->add_option("--pose-distribution", o->distribution,
                "uniform: angles ~ U(-max, max); normal: ~ N(0, (max/2)^2) truncated")
      ->check(CLI::IsMember({"uniform", "normal"}))
      ->capture_default_str();
  s->add_option_function<float>(
       "--yaw-max", [o](float yaw) { o->config.pose.yaw_max = yaw; },
       "Largest |yaw| in degrees. Default: the model's yaw limit, the largest yaw at which it "
       "shows none of its inside (a back-less face turned further is a hollow mask, which no "
       "photo shows; the default face: 50, so it is +-50; shr model-info prints a model's). The paper: 90")
      ->check(CLI::Range(0.0f, 90.0f));
  s->add_option("--pitch-max", c.pose.pitch_max, "Largest |pitch| in degrees")
      ->check(CLI::Range(0.0f, 90.0f))
      ->capture_default_str();
  s->add_option("--roll-max", c.pose.roll_max, "Largest |roll| in degrees")
      ->check(CLI::Range(0.0f, 180.0f))
      ->capture_default_str();
  s->add_option("--pose", o->fixed, "Fix every sample at YAW PITCH ROLL degrees instead")
      ->expected(3)
      ->check(CLI::Range(-180.0f, 180.0f));
  s->add_option("--shape-truncation", c.shape_truncation,
                "Identity coefficients ~ N(0, 1) truncated at this; 0: the mean (generic) shape")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  s->add_option("--expression-sigma", c.expression_sigma, "Expression coefficients' sigma; 0: none")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  s->add_option("--image-size", o->image, "Image side in pixels")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  s->add_option("--map-size", o->maps, "Confidence map side (the paper: 80)")
      ->check(CLI::Range(4, 1024))
      ->capture_default_str();
  s->add_option("--detector", o->detector,
                "JSON file of detector-model parameters to change (names as in a sample's "
                "provenance.config.detector; see core/synthetic/include/shr/synthetic/detector_model.h)");
  s->add_option("--threads", o->threads, "Worker threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  s->add_flag("--overwrite", o->overwrite, "Replace the samples of an existing dataset");
  s->callback([o, s] { synth(*o, *s); });
}

}  // namespace shr::app
