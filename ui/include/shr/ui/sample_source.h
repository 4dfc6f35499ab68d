// Where the viewer's samples come from: a dataset folder, or the synthetic world directly.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shr/data/sample_io.h"
#include "shr/model/face_model.h"
#include "shr/synthetic/synthetic_world.h"
#include "shr/ui/scene.h"

namespace shr::ui {

class DatasetReview;

// A landmark baseline the app supplies (ui links none; the app's is dlib): its 19 FPs (2 x 19)
// of a sample with true landmarks, none where its own face detector misses the face. Called
// from the table's worker only.
using LandmarkBaseline = std::function<std::optional<Eigen::Matrix2Xf>(const Sample&)>;

class SampleSource {
 public:
  SampleSource();
  virtual ~SampleSource();
  virtual std::string title() const = 0;
  virtual int size() const = 0;
  virtual std::string label(int index) const = 0;
  // Throws std::runtime_error (naming the file) when the sample cannot be read.
  virtual Scene load(int index) = 0;
  // The generator's settings, for sources that generate (the panel edits them).
  virtual SynthConfig* generator_config() { return nullptr; }
  // What load() registers with (the shipped models; the policy is the viewer's choice).
  Engine& engine() { return engine_; }
  // Detects sample `index`'s maps around `box` (a landmark box in image pixels, drawn by the
  // user) from now on; false for sources whose samples take no box (the synthetic world).
  virtual bool set_face_box(int /*index*/, const cv::Rect2f& /*box*/) { return false; }
  // A source of the same samples for a worker thread (with this engine), for sources that
  // can be reviewed as a whole; null for the others.
  virtual std::unique_ptr<SampleSource> worker_copy() const { return nullptr; }
  // The review of all the samples, when one was attached (review.h).
  DatasetReview* review() const { return review_.get(); }
  void attach_review(std::unique_ptr<DatasetReview> review);
  // The table's landmark baseline (none: its column stays empty); worker copies keep it.
  const LandmarkBaseline& landmark_baseline() const { return baseline_; }
  void set_landmark_baseline(LandmarkBaseline baseline) { baseline_ = std::move(baseline); }

 protected:
  Engine engine_;
  LandmarkBaseline baseline_;

 private:
  std::unique_ptr<DatasetReview> review_;
};

// How an entry is read: read_dataset_entry, or the app's reader, which also gives photos and
// entries without maps FP-net's and NFP-net's (they need libtorch, which ui does without),
// around the landmark box given (else the face detector's); it throws NoFaceFound
// (face_detection.h) for a photo with no face found.
using EntryReader = std::function<Sample(const std::string& path, const std::optional<cv::Rect2f>& box)>;
Sample read_entry_as_saved(const std::string& path, const std::optional<cv::Rect2f>& box);

// The entries of a dataset folder (sample_io.h), or one file (a sample, or a photo with a
// reader that takes photos). Models are the engine's set-up's (the one a sample names, loaded
// once each; the default model for samples that name none); a model that does not load leaves
// its samples without a mesh, with a note. A photo with no face found is shown as it is, with
// a note, for the user to draw its box.
class DatasetSource : public SampleSource {
 public:
  // Throws when the folder holds no samples.
  explicit DatasetSource(std::string dir, EntryReader reader = read_entry_as_saved);
  std::string title() const override { return dir_; }
  int size() const override { return static_cast<int>(entries_.size()); }
  std::string label(int index) const override;
  Scene load(int index) override;
  bool set_face_box(int index, const cv::Rect2f& box) override;
  std::unique_ptr<SampleSource> worker_copy() const override;

 private:
  std::string dir_;
  EntryReader reader_;
  std::vector<std::string> entries_;
  std::map<int, cv::Rect2f> boxes_;  // given by hand, by entry
};

// Samples made on demand by the synthetic world, sample i with (seed, i).
class GeneratorSource : public SampleSource {
 public:
  GeneratorSource(FaceModel model, std::string model_ref, SynthConfig config, uint64_t seed);
  std::string title() const override { return "synthetic world (" + model_.name + ")"; }
  int size() const override { return kSize; }
  std::string label(int index) const override { return "synthetic " + std::to_string(index); }
  Scene load(int index) override;
  SynthConfig* generator_config() override { return &config_; }

 private:
  static constexpr int kSize = 1000000;
  FaceModel model_;
  std::string model_ref_;
  SynthConfig config_;
  uint64_t seed_;
};

// The viewer's built-in default: an occluded, non-frontal synthetic face of the default model
// (yaw 35, pitch -8, roll 6, 16% of the face ROI occluded). With this seed, its first sample's
// patch hides four FPs, so the default view shows every kind of landmark.
SynthConfig default_generator_config();
inline constexpr uint64_t kDefaultSampleSeed = 15;

}  // namespace shr::ui
