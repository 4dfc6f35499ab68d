// shr train-detector --net fp|nfp --data DIR... --out DIR: FP-net or NFP-net on photos with
// ground-truth landmarks (300-W layout), with a validation split by photo.
#include "commands.h"
#include "learning.h"

namespace shr::app {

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
  c->add_option("--limit", o->limit, "Use at most this many training and validation faces (0: all)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--epochs", s.epochs, "Passes over the training faces")->check(CLI::PositiveNumber)->capture_default_str();
  c->add_option("--batch", s.batch, "Faces per step")->check(CLI::PositiveNumber)->capture_default_str();
  c->add_option("--lr", s.learning_rate, "Adam's learning rate (cosine-decayed to 1/20)")
      ->check(CLI::Range(1e-7f, 1.0f))
      ->capture_default_str();
  c->add_option("--width", s.width, "Channels at the 80x80 scale (doubling per coarser scale)")
      ->check(CLI::Range(4, 64))
      ->capture_default_str();
  c->add_option("--sigma", s.sigma, "Target Gaussian width, map pixels")->check(CLI::PositiveNumber)->capture_default_str();
  c->add_option("--rotation", a.rotation, "Augmentation: rotation range, degrees")
      ->check(CLI::Range(0.0f, 180.0f))
      ->capture_default_str();
  c->add_option("--scale", a.scale, "Augmentation: scale range (log-uniform in 1/(1+s)..1+s)")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  c->add_option("--translation", a.translation, "Augmentation: shift range, fraction of the view")
      ->check(CLI::Range(0.0f, 0.5f))
      ->capture_default_str();
  c->add_option("--colour", a.colour, "Augmentation: contrast/brightness/saturation jitter")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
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
  c->add_option("--init", s.init, "Start from this network (the .json shr train-detector wrote, or the .pt it names): fine-tuning");
  c->add_option("--seed", s.seed, "Seed of the weights, the order and the augmentation")->capture_default_str();
  c->add_option("--threads", s.threads, "Threads")->check(CLI::PositiveNumber)->capture_default_str();
  c->add_flag("--resume", o->resume, "Continue the run in --out from its checkpoint");
  add_distributed_options(*c, o->distributed);
  c->callback([o] { learning().train_detector(*o); });
}

}  // namespace shr::app
