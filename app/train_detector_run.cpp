// shr train-detector's run, in the torch plugin (learning.h).
#include <cstdio>
#include <memory>

#include "dataset_loading.h"
#include "distributed_options.h"
#include "learning_runs.h"
#include "progress.h"
#include "shr/learn/detector_training.h"

namespace shr::app {

namespace {

// The faces of `dirs` with ground-truth landmarks, split by photo (or all of them as
// training when `validation` names its own folders).
void read_faces(const TrainDetectorOptions& o, std::vector<Sample>& train,
                std::vector<Sample>& validation) {
  for (const std::string& dir : o.data)
    for (Sample& s : load_whole_dataset(dir)) {
      if (!s.truth) continue;
      const bool held_out = o.validation.empty() && in_validation_split(s.id, o.validation_fraction);
      (held_out ? validation : train).push_back(std::move(s));
    }
  for (const std::string& dir : o.validation)
    for (Sample& s : load_whole_dataset(dir))
      if (s.truth) validation.push_back(std::move(s));
  if (o.limit > 0 && static_cast<int>(train.size()) > o.limit) train.resize(o.limit);
  if (o.limit > 0 && static_cast<int>(validation.size()) > o.limit) validation.resize(o.limit);
}

}  // namespace

void run_train_detector(TrainDetectorOptions o) {
  o.settings.fp = o.net == "fp";
  // Joined first: a rank that cannot meet the others fails before it reads the faces.
  const ProcessGroup group(process_group_settings(o.distributed));
  quiet_unless_rank_0(group);
  std::vector<Sample> train, validation;
  read_faces(o, train, validation);
  std::printf("%s-net: %zu training faces, %zu validation faces", o.net.c_str(), train.size(),
              validation.size());
  if (group.size() > 1) std::printf(", on %d processes", group.size());
  std::printf("\n");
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
  train_detector(train, validation, o.settings, o.out, o.resume, progress, &group);
  std::printf("wrote %s/%s.json\n", o.out.c_str(), detector_stem(o.settings.fp).c_str());
}

}  // namespace shr::app
