// What `shr register`, `shr maps` and the dataset commands share for real photos: the FP-net
// and NFP-net (the shipped ones unless given), and how a photo or a dataset entry without
// maps gets them. The face's landmark box is, in this order: for an entry with ground truth,
// the face detector's face that matches the annotation (face_detection.h's matching_face;
// the true landmark box where it finds none, counted), or with --crop truth the true
// landmark box itself (an oracle no user has); --box; or the face detector's largest face.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "shr/data/face_detection.h"
#include "shr/data/sample.h"
#include "shr/data/sample_io.h"
#include "shr/detection/torchscript_detector.h"

namespace shr::app {

struct DetectorOptions {
  std::string fp_net = default_detector_path(true), nfp_net = default_detector_path(false);
  std::vector<float> box;
  float context = kViewContext;
  std::string cascade = default_face_cascade();
  std::string crop = "detector";  // of entries with ground truth: "detector" or "truth"
  bool replace_maps = false;  // run the networks on entries that have maps of their own too
};

// How the crops of entries with ground truth are chosen (DetectorOptions::crop's rule), for
// provenance and table labels.
std::string crop_rule(const std::string& crop);

void add_detector_options(CLI::App& c, DetectorOptions& o);

// The train / validation split of shr train-detector, for commands that read its data.
struct SplitOptions {
  std::string split = "all";
  float validation_fraction = 0.15f;
};
void add_split_options(CLI::App& c, SplitOptions& o);
// The entries of dataset folders (and files given as they are) in the split.
std::vector<std::string> entries_in_split(const std::vector<std::string>& inputs, const SplitOptions& o);

// True for an image file (.jpg, .jpeg, .png, .bmp), which `read` takes as a photo.
bool is_photo(const std::string& path);

class DetectorContext {
 public:
  explicit DetectorContext(DetectorOptions options) : options_(std::move(options)) {}
  // A dataset entry (.json, .pts) or a photo, with its maps: the entry's own, or the
  // networks' (loaded on first use), detected around `box` when given (a landmark box in image
  // pixels, as --box; the viewer's hand-drawn one). With ImagePixels::Skipped, an entry that
  // keeps its own maps comes without its image (sample_io.h). Thread-safe. Throws naming the
  // path when the image does not load, NoFaceFound (face_detection.h) when no face is found.
  Sample read(const std::string& path, const std::optional<cv::Rect2f>& box = std::nullopt,
              ImagePixels pixels = ImagePixels::Decoded);
  // The networks, loaded on first use.
  const TorchScriptDetector& fp();
  const TorchScriptDetector& nfp();
  const DetectorOptions& options() const { return options_; }

 private:
  void load();
  DetectorOptions options_;
  std::once_flag loaded_;
  std::unique_ptr<TorchScriptDetector> fp_, nfp_;
};

}  // namespace shr::app
