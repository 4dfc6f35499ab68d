// Training FP-net (19 maps, H_a) and NFP-net (21 maps, H_b) on photos with ground-truth
// landmarks (300-W), apart from each other as the paper insists. Each face is seen as an
// augmented view (face_view.h); the networks regress a Gaussian of `sigma` map pixels at
// every landmark, occluded ones included (300-W marks where they are, and the paper's FP-net
// "is forced to make a prediction"). Adam, cosine learning-rate decay, a checkpoint every
// epoch (resumable: the same run continues), deterministic for a seed and thread count.
//
// What a run writes to its folder:
//   fp_net.pt / nfp_net.pt    TorchScript of the epoch with the lowest validation NME
//   fp_net.json / nfp_net.json  its shr-detector description (torchscript_detector.h)
//   training.csv              epoch, train loss, validation loss and NME, seconds
//   checkpoint/               the last epoch's network, optimiser and history, for --resume
// In shr_learn: it needs libtorch.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "shr/data/face_view.h"
#include "shr/data/sample.h"
#include "shr/data/validation_split.h"
#include "shr/learn/process_group.h"

namespace shr {

struct DetectorTrainingSettings {
  bool fp = true;         // FP-net, else NFP-net
  int width = 16;         // channels at the 80x80 scale (detector_network.h)
  int epochs = 28;
  int batch = 8;
  float learning_rate = 5e-3f;  // Adam; cosine-decayed to 1/20 of it at the last epoch
  float sigma = 1.5f;           // target Gaussian, map pixels (the synthetic world's 1.3-1.8)
  // A landmark under an occluder of the view gets a weaker, broader target: this peak and
  // this many times sigma (1 and 1: as visible, the network "forced to make a prediction").
  // What the paper's visibility inference reads is that occluded landmarks answer weakly
  // (its Fig. 2); 300-W marks occluded landmarks where they are, and a network trained to
  // find them anyway answers as strongly as for visible ones (measured: FP-net's maps then
  // tell the visibility classifier nothing, held-out accuracy 0.734 at chance 0.731).
  float occluded_amplitude = 0.3f, occluded_spread = 2.0f;
  float context = kViewContext;
  AugmentationSettings augmentation;
  uint64_t seed = 1;
  int threads = 2;
  std::string init;  // a network of the same kind (its .pt) to start from; empty: new weights
};

struct DetectorEpoch {
  int epoch = 0;
  double train_loss = 0;       // per face: weighted squared error summed over maps and pixels
  double validation_loss = 0;  // the same on the validation views (no augmentation)
  double validation_nme = 0;   // mean landmark error (map maxima) over ω, NaN without validation
  double seconds = 0;
};

struct DetectorTrainingProgress {
  std::function<void(int done, int total, double loss)> batch;  // within an epoch
  std::function<void(const DetectorEpoch&)> epoch;
};

// Trains into `out_dir`, from its checkpoint when `resume`. Throws std::invalid_argument for
// no training samples, a sample without an image or landmarks, or a checkpoint made with other
// settings; std::runtime_error when a file cannot be written or read.
//
// Data parallel over `group` (null: this process alone), every rank given the same faces:
// `batch` is the group's, each rank takes its share of each batch and of the validation
// faces, the gradients are summed over the ranks, and rank 0 alone writes. Batch
// normalisation sees each rank's share, so the result is close to, not the same as, one
// process's on the same batches.
std::vector<DetectorEpoch> train_detector(const std::vector<Sample>& train,
                                          const std::vector<Sample>& validation,
                                          const DetectorTrainingSettings& settings,
                                          const std::string& out_dir, bool resume,
                                          const DetectorTrainingProgress& progress = {},
                                          const ProcessGroup* group = nullptr);

// The file stem of a run's network ("fp_net" or "nfp_net").
std::string detector_stem(bool fp);

}  // namespace shr
