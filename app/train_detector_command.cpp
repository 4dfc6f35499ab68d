// shr train-detector --net fp|nfp --data DIR... --out DIR: FP-net or NFP-net on photos with
// ground-truth landmarks (300-W layout), with a validation split by photo.
#include <cmath>
#include <cstdio>

#include "command_line.h"
#include "commands.h"
#include "dataset_loading.h"
#include "progress.h"
#include "shr/learn/detector_training.h"

namespace shr::app {

namespace {

struct TrainDetectorOptions {
  std::string net = "fp", out;
  std::vector<std::string> data, validation;
  float validation_fraction = 0.15f;
  int limit = 0;
  bool resume = false;
  DetectorTrainingSettings settings;
};

// The faces of `dirs` with ground-truth landmarks, split by photo (or all of them as
// training when `validation` names its own folders).
void read_faces(const TrainDetectorOptions& o, std::vector<Sample>& train,
                std::vector<Sample>& validation) {
  for (const std::string& dir : o.data)
    for (Sample& s : load_dataset(dir)) {
      if (!s.truth) continue;
      const bool held_out = o.validation.empty() && in_validation_split(s.id, o.validation_fraction);
      (held_out ? validation : train).push_back(std::move(s));
    }
  for (const std::string& dir : o.validation)
    for (Sample& s : load_dataset(dir))
      if (s.truth) validation.push_back(std::move(s));
  if (o.limit > 0 && static_cast<int>(train.size()) > o.limit) train.resize(o.limit);
  if (o.limit > 0 && static_cast<int>(validation.size()) > o.limit) validation.resize(o.limit);
}

}  // namespace

void add_train_detector_command(CLI::App& cli) {
  auto o = std::make_shared<TrainDetectorOptions>();
  DetectorTrainingSettings& s = o->settings;
  AugmentationSettings& a = s.augmentation;
  CLI::App* c = cli.add_subcommand(
      "train-detector",
      "Train FP-net (19 maps, H_a) or NFP-net (21 maps, H_b) on photos with 300-W landmarks; "
      "writes the TorchScript network with its shr-detector description (for shr maps), "
      "training.csv and a checkpoint every epoch");
  c->add_option("--net", o->net, "fp or nfp")->check(CLI::IsMember({"fp", "nfp"}))->capture_default_str();
  c->add_option("--data", o->data, "Dataset folders (300-W .pts with images, or samples)")->required();
  c->add_option("--out", o->out, "Folder for the network, its description and checkpoints")->required();
  c->add_option("--validation", o->validation, "Validation folders (default: a split of --data)");
  c->add_option("--validation-fraction", o->validation_fraction,
                "Photos of --data held out for validation (a stable hash of each photo's name)")
      ->check(CLI::Range(0.0f, 0.9f))
      ->capture_default_str();
  c->add_option("--limit", o->limit, "Use at most this many training and validation faces (0: all)");
  c->add_option("--epochs", s.epochs, "Passes over the training faces")->check(CLI::PositiveNumber)->capture_default_str();
  c->add_option("--batch", s.batch, "Faces per step")->check(CLI::PositiveNumber)->capture_default_str();
  c->add_option("--lr", s.learning_rate, "Adam's learning rate (cosine-decayed to 1/20)")->capture_default_str();
  c->add_option("--width", s.width, "Channels at the 80x80 scale (doubling per coarser scale)")
      ->check(CLI::Range(4, 64))
      ->capture_default_str();
  c->add_option("--sigma", s.sigma, "Target Gaussian width, map pixels")->check(CLI::PositiveNumber)->capture_default_str();
  c->add_option("--rotation", a.rotation, "Augmentation: rotation range, degrees")->capture_default_str();
  c->add_option("--scale", a.scale, "Augmentation: scale range (log-uniform in 1/(1+s)..1+s)")->capture_default_str();
  c->add_option("--translation", a.translation, "Augmentation: shift range, fraction of the view")->capture_default_str();
  c->add_option("--colour", a.colour, "Augmentation: contrast/brightness/saturation jitter")->capture_default_str();
  c->add_option("--occlusion-probability", a.occlusion_probability, "Augmentation: views given an occluder")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  c->add_flag("!--no-mirror", a.mirror, "Augmentation: do not mirror half of the views");
  c->add_option("--occluded-amplitude", s.occluded_amplitude,
                "Target peak of a landmark under an occluder (1: as if visible)")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  c->add_option("--occluded-spread", s.occluded_spread, "Its target's width, times --sigma")
      ->check(CLI::Range(1.0f, 10.0f))
      ->capture_default_str();
  c->add_option("--init", s.init, "Start from this network (a .pt of shr train-detector): fine-tuning");
  c->add_option("--seed", s.seed, "Seed of the weights, the order and the augmentation")->capture_default_str();
  c->add_option("--threads", s.threads, "Threads")->check(CLI::PositiveNumber)->capture_default_str();
  c->add_flag("--resume", o->resume, "Continue the run in --out from its checkpoint");
  c->callback([o] {
    o->settings.fp = o->net == "fp";
    std::vector<Sample> train, validation;
    read_faces(*o, train, validation);
    std::printf("%s-net: %zu training faces, %zu validation faces\n", o->net.c_str(), train.size(),
                validation.size());
    std::fflush(stdout);
    std::unique_ptr<Progress> bar;
    DetectorTrainingProgress progress;
    int shown_epoch = 0;
    progress.batch = [&](int done, int total, double loss) {
      if (!bar) bar = std::make_unique<Progress>("epoch " + std::to_string(++shown_epoch), total);
      bar->set_note("loss " + std::to_string(loss).substr(0, 6));
      bar->advance_to(done);
    };
    progress.epoch = [&](const DetectorEpoch& e) {
      if (bar) bar->finish(), bar.reset();
      shown_epoch = e.epoch;
      std::printf("epoch %d: train loss %.4f, validation loss %.4f, validation NME %.4f (%.0f s)\n",
                  e.epoch, e.train_loss, e.validation_loss, e.validation_nme, e.seconds);
      std::fflush(stdout);
    };
    train_detector(train, validation, o->settings, o->out, o->resume, progress);
    std::printf("wrote %s/%s.json\n", o->out.c_str(), detector_stem(o->settings.fp).c_str());
  });
}

}  // namespace shr::app
