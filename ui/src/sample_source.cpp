#include "shr/ui/sample_source.h"

#include <filesystem>

#include "shr/data/face_detection.h"
#include "shr/data/sample_io.h"
#include "shr/ui/review.h"

namespace shr::ui {

SampleSource::SampleSource() = default;
SampleSource::~SampleSource() = default;  // here, where DatasetReview is complete

void SampleSource::attach_review(std::unique_ptr<DatasetReview> review) {
  review_ = std::move(review);
}

Sample read_entry_as_saved(const std::string& path, const std::optional<cv::Rect2f>& box) {
  if (box) {
    throw std::runtime_error(path + ": its maps are read as saved; detecting them around another "
                             "box needs the detector networks (shr-studio's reader)");
  }
  return read_dataset_entry(path);
}

std::unique_ptr<SampleSource> DatasetSource::worker_copy() const {
  auto copy = std::make_unique<DatasetSource>(dir_, reader_);
  copy->engine() = engine_;
  copy->boxes_ = boxes_;
  copy->set_landmark_baseline(baseline_);
  return copy;
}

bool DatasetSource::set_face_box(int index, const cv::Rect2f& box) {
  boxes_[index] = box;
  return true;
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
  const auto box = boxes_.find(index);
  Sample sample;
  try {
    sample = reader_(entries_.at(index), box == boxes_.end() ? std::nullopt
                                                              : std::optional<cv::Rect2f>(box->second));
  } catch (const NoFaceFound& e) {
    // The photo as it is, for the user to give the face's box.
    Scene scene;
    scene.sample.id = std::filesystem::path(entries_.at(index)).stem().string();
    scene.sample.image = e.image;
    scene.source = dir_;
    scene.note = std::string(e.what()) + "; or draw it: Shift+drag over the face";
    scene.no_face_found = true;
    return scene;
  }
  // A sample with maps is registered, with the model the user named or the one it names (the
  // set-up's rule, models loaded once each); a known pose is projected with its own model.
  std::string note;
  const auto load = [&](auto&& which) -> std::shared_ptr<const FaceModel> {
    try {
      return (engine_.setup.get()->*which)(sample);
    } catch (const std::exception& e) {
      note = std::string("no mesh: ") + e.what();
      return nullptr;
    }
  };
  const bool maps = sample.fp_maps && sample.nfp_maps;
  const bool pose = sample.truth && sample.truth->pose;
  const auto model = maps ? load(&RegistrationSetup::face_model) : nullptr;
  const auto truth = pose ? load(&RegistrationSetup::truth_model) : nullptr;
  Scene scene = make_scene(std::move(sample), model.get(), truth.get(), engine_);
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
  // Poses drawn at random ("fixed pose" unticked) stay within the model's yaw limit, measured once.
  if (!config_.pose.fixed && !config_.pose.yaw_max) config_ = for_model(config_, model_);
  Scene scene =
      make_scene(synthesize(model_, model_ref_, config_, seed_, index), &model_, &model_, engine_);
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
