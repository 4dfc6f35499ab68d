// What `shr register`, `shr maps` and the dataset commands share for real photos: the face
// detector (YuNet unless chosen), the FP-net and NFP-net (the shipped ones unless given), and
// how a photo or a dataset entry without maps gets them. The face's landmark box is, in this
// order: the box given (the viewer's, --box); for an entry with ground truth, the face
// detector's face that matches the annotation (face_detection.h's matching_face; where it
// finds none the face is not found: NoFaceFound, counted by the tables, never registered),
// or with --crop truth the true landmark box itself (an oracle no user has); for a photo, the
// face chosen among the detector's faces (--face, --largest).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "shr/baselines/face_detectors.h"
#include "shr/data/face_detection.h"
#include "shr/data/sample.h"
#include "shr/data/sample_io.h"
#include "shr/detection/torchscript_detector.h"

namespace shr::app {

struct DetectorOptions {
  std::string fp_net = default_detector_path(true), nfp_net = default_detector_path(false);
  std::vector<float> box;
  float context = kViewContext;
  std::string face_detector = kDefaultFaceDetector;  // face_detectors.h's names
  std::string cascade = default_face_cascade();       // haar's
  std::string crop = "detector";  // of entries with ground truth: "detector" or "truth"
  std::optional<int> face;        // of a photo's faces, the K-th (0: the detector's best)
  bool largest = false;           // of a photo's faces, the largest
  bool upright = false;           // turn the networks' crop by the face's roll (its eyes)
  bool flip_test = false;         // average the maps with the mirrored crop's
  bool replace_maps = false;  // run the networks on entries that have maps of their own too
};

// How the crops of entries with ground truth are chosen (DetectorOptions::crop's rule and the
// face detector's name), for provenance and table labels.
std::string crop_rule(const std::string& crop, const std::string& face_detector = kDefaultFaceDetector);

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
  // path when the image does not load, NoFaceFound (face_detection.h) when no face is found
  // (or, for a photo, not the one --face asks for). The sample's provenance lists every face
  // the detector found ("faces": box, score, points).
  Sample read(const std::string& path, const std::optional<cv::Rect2f>& box = std::nullopt,
              ImagePixels pixels = ImagePixels::Decoded);
  // Every face the detector finds in a photo: one sample each, the K-th with id STEM_faceK
  // (STEM alone where there is one face). Throws NoFaceFound where there is none.
  std::vector<Sample> read_every_face(const std::string& photo);
  // The face detector, loaded on first use.
  const FaceDetector& face_detector();
  // The networks, loaded on first use.
  const TorchScriptDetector& fp();
  const TorchScriptDetector& nfp();
  const DetectorOptions& options() const { return options_; }

 private:
  void load();
  Sample photo_face(const std::string& path, const cv::Mat& rgb, const std::vector<FaceDetection>& faces,
                    const cv::Rect2f& box, const std::string& from, const std::optional<FaceDetection>& face,
                    const std::string& id);
  // A photo's pixels; its faces, or NoFaceFound.
  static cv::Mat photo_pixels(const std::string& path);
  std::vector<FaceDetection> photo_faces(const std::string& path, const cv::Mat& rgb);
  // The roll the networks' crop is turned by: the face's (face_roll) with --upright, else 0.
  float crop_roll(const std::optional<FaceDetection>& face) const;
  DetectorOptions options_;
  std::once_flag loaded_, detector_loaded_;
  std::unique_ptr<TorchScriptDetector> fp_, nfp_;
  std::unique_ptr<FaceDetector> face_detector_;
};

}  // namespace shr::app
