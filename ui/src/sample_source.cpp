#include "shr/ui/sample_source.h"

#include <filesystem>

#include "shr/data/sample_io.h"
#include "shr/ui/review.h"

namespace shr::ui {

SampleSource::SampleSource() = default;
SampleSource::~SampleSource() = default;  // here, where DatasetReview is complete

void SampleSource::attach_review(std::unique_ptr<DatasetReview> review) {
  review_ = std::move(review);
}

std::unique_ptr<SampleSource> DatasetSource::worker_copy() const {
  auto copy = std::make_unique<DatasetSource>(dir_, reader_);
  copy->engine() = engine_;
  return copy;
}

DatasetSource::DatasetSource(std::string dir, EntryReader reader)
    : dir_(std::move(dir)),
      reader_(std::move(reader)),
      entries_(std::filesystem::is_regular_file(dir_) ? std::vector<std::string>{dir_}
                                                      : list_dataset(dir_)) {}

std::string DatasetSource::label(int index) const {
  return std::filesystem::path(entries_.at(index)).stem().string();
}

Scene DatasetSource::load(int index) {
  Sample sample = reader_(entries_.at(index));
  std::string note;
  // A sample with maps is registered; a known pose is projected. Photos name no model: the
  // default one registers them (the set-up's rule, models loaded once each).
  const bool named = sample.truth && !sample.truth->model.empty();
  std::shared_ptr<const FaceModel> model;
  if ((named && sample.truth->pose) || (sample.fp_maps && sample.nfp_maps)) {
    try {
      model = engine_.setup->face_model(sample);
    } catch (const std::exception& e) {
      note = std::string("no mesh: ") + e.what();
    }
  }
  const FaceModel* m = model.get();
  Scene scene = make_scene(std::move(sample), m, engine_);
  scene.source = dir_;
  scene.entry = entries_.at(index);
  if (!note.empty()) scene.note = note;
  return scene;
}

GeneratorSource::GeneratorSource(FaceModel model, std::string model_ref, SynthConfig config,
                                 uint64_t seed)
    : model_(std::move(model)),
      model_ref_(std::move(model_ref)),
      config_(std::move(config)),
      seed_(seed) {}

Scene GeneratorSource::load(int index) {
  Scene scene = make_scene(synthesize(model_, model_ref_, config_, seed_, index), &model_, engine_);
  scene.source = title();
  return scene;
}

SynthConfig default_generator_config() {
  SynthConfig c;
  c.pose.fixed = Eigen::Vector3f(35.0f, -8.0f, 6.0f);
  c.occlusion_levels = {0.16f};
  return c;
}

}  // namespace shr::ui
