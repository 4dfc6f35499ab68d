// A user's own landmark heatmap network (an FP-net giving H_a, or an NFP-net giving H_b),
// exported with torch.jit.save and described by a small JSON file, format "shr-detector"
// version 1:
//
//   { "format": "shr-detector", "version": 1,
//     "net": "fp",                      // "fp": 19 maps (H_a), "nfp": 21 maps (H_b)
//     "module": "fp_net.pt",            // the TorchScript file, relative to this file
//     "input": { "width": 256, "height": 256,
//                "mean": [0.485, 0.456, 0.406], "std": [0.229, 0.224, 0.225] },
//     "output": { "width": 80, "height": 80,
//                 "order": ["r_brow_outer", ...] },   // optional: the maps' landmark names
//     "feature_output": 1,              // optional: forward returns a tuple, this element is
//                                       // the retrieval feature f_M
//     "visibility": "visibility.json",  // optional, FP-nets: the visibility classifier
//                                       // trained on this network's maps (visibility.h)
//     "references": "references.json",  // optional, FP-nets: the reference database of
//                                       // its retrieval feature (sensible_points.h)
//     "policy": "policy.json" }         // optional, FP-nets: the policy networks trained
//                                       // on this network's maps (policy_network.h)
//
// The network takes one RGB crop of the face as float32 [1, 3, H, W], values in [0, 1] then
// (v - mean) / std per channel, and returns [1, K, h, w] (or a tuple whose element 0 is
// that). Maps given in another order are put in the layout's (landmark_layout.h). The module
// runs in libtorch through the torch runtime plugin (torch_runtime.h), loaded with the first
// network.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "shr/data/confidence_maps.h"
#include "shr/detection/torch_runtime.h"

namespace shr {

struct DetectorDescription {
  bool fp = true;  // else an NFP-net
  std::string module_path;  // resolved against the description's folder
  cv::Size input{256, 256};
  std::array<float, 3> mean{0, 0, 0}, stddev{1, 1, 1};
  cv::Size output{kDefaultMapSize, kDefaultMapSize};
  std::vector<int> order;  // layout index of each output map, in output order
  std::optional<int> feature_output;
  std::string visibility, references, policy;  // resolved against the description's folder; empty: none

  int map_count() const;
};

// Throws std::runtime_error naming the file and the field that is wrong.
DetectorDescription load_detector_description(const std::string& path);

// Sets libtorch's intra-op threads (process wide; libtorch's default here is 1); loads the
// torch runtime.
void torch_threads(int threads);

// The shipped networks: assets/detectors/fp_net.json or nfp_net.json (assets/README.md).
std::string default_detector_path(bool fp);

struct DetectorOutput {
  ConfidenceMaps maps;    // in the layout's order; map_to_image maps onto the crop given
  Eigen::VectorXf feature;  // empty without a feature output
};

class TorchScriptDetector {
 public:
  // Loads the description and its module; throws std::runtime_error naming what is wrong.
  // `flip_test`: each run also looks at the mirrored crop and averages the two maps of each
  // landmark (its mirror's map flipped back): test-time augmentation at twice the time.
  explicit TorchScriptDetector(const std::string& description_path, bool flip_test = false);
  ~TorchScriptDetector();
  TorchScriptDetector(TorchScriptDetector&&) noexcept;
  TorchScriptDetector& operator=(TorchScriptDetector&&) noexcept;

  const DetectorDescription& description() const { return description_; }
  const std::string& path() const { return path_; }  // the description file

  bool flip_test() const { return flip_test_; }
  // The maps of a face crop (RGB CV_8UC3, any size: resized to the network's input). Throws
  // std::runtime_error when the network's outputs do not match its description.
  DetectorOutput run(const cv::Mat& crop_rgb) const;

 private:
  std::string path_;
  DetectorDescription description_;
  std::unique_ptr<ScriptModule> module_;
  bool flip_test_ = false;

  DetectorOutput run_once(const cv::Mat& crop_rgb) const;
};

}  // namespace shr
