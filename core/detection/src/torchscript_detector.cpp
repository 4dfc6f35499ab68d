#include "shr/detection/torchscript_detector.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "shr/detection/network_input.h"
#include "shr/common/asset_dir.h"
#include "shr/common/json_file.h"
#include "shr/common/limits.h"
#include "shr/data/face_view.h"
#include "shr/detection/torch_runtime.h"
#include "shr/model/landmark_layout.h"

namespace shr {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> layout_names(bool fp) {
  std::vector<std::string> names;
  if (fp) {
    for (const auto& l : fp_layout()) names.emplace_back(l.name);
  } else {
    for (const auto& l : nfp_layout()) names.emplace_back(l.name);
  }
  return names;
}

// A width and height of 1 to `max` pixels (limits.h: a CPU runs the net on every face).
cv::Size positive_size(const JsonValue& j, int max) {
  return {j.at("width").integer(1, max), j.at("height").integer(1, max)};
}

// An (R, G, B) triple, or `fallback` for each when absent.
std::array<float, 3> triple(const JsonValue& j, std::string_view field, float fallback) {
  std::array<float, 3> v{fallback, fallback, fallback};
  if (const auto values = j.find(field)) v = values->reals<3>();
  return v;
}

// A file the description names: absolute, or relative to the description's folder.
std::string beside(const JsonValue& file, const std::string& path) {
  const fs::path p = file.text();
  return (p.is_absolute() ? p : fs::path(path).parent_path() / p).string();
}

}  // namespace

int DetectorDescription::map_count() const { return fp ? kNumFPs : kNumNFPs; }

void torch_threads(int threads) { torch_runtime().set_threads(threads); }

std::string default_detector_path(bool fp) {
  return (fs::path(asset_dir()) / "detectors" / (fp ? "fp_net.json" : "nfp_net.json")).string();
}

DetectorDescription load_detector_description(const std::string& path) {
  const JsonDocument doc = read_json_file(path, "the detector description");
  const JsonValue root = doc.root();
  check_format(root, "shr-detector", 1);
  DetectorDescription d;
  const JsonValue net = root.at("net");
  if (net.text() != "fp" && net.text() != "nfp") net.fail("is not fp or nfp");
  d.fp = net.text() == "fp";
  d.module_path = beside(root.at("module"), path);
  const JsonValue input = root.at("input");
  d.input = positive_size(input, limits::kMaxDetectorInputSide);
  d.mean = triple(input, "mean", 0.0f);
  d.stddev = triple(input, "std", 1.0f);
  for (float s : d.stddev)
    if (!(s > 0)) input.at("std").fail("must be positive");
  const JsonValue output = root.at("output");
  d.output = positive_size(output, limits::kMaxMapSide);
  const std::vector<std::string> names = layout_names(d.fp);
  if (const auto order = output.find("order")) {
    const std::vector<JsonValue> listed = order->elements();
    if (listed.size() != names.size())
      order->fail("names " + std::to_string(listed.size()) + " maps, the layout has " +
                  std::to_string(names.size()));
    std::vector<bool> seen(names.size(), false);
    for (const JsonValue& entry : listed) {
      const std::string name = entry.text();
      const auto at = std::find(names.begin(), names.end(), name);
      if (at == names.end() || seen[static_cast<size_t>(at - names.begin())])
        entry.fail("is '" + name + "': not a landmark of the " + net.text() +
                   " layout, or one named before");
      seen[static_cast<size_t>(at - names.begin())] = true;
      d.order.push_back(static_cast<int>(at - names.begin()));
    }
  } else {
    for (size_t k = 0; k < names.size(); ++k) d.order.push_back(static_cast<int>(k));
  }
  if (const auto v = root.find("visibility")) d.visibility = beside(*v, path);
  if (const auto r = root.find("references")) d.references = beside(*r, path);
  if (const auto p = root.find("policy")) d.policy = beside(*p, path);
  if (const auto feature = root.find("feature_output")) {
    d.feature_output = feature->integer(1, std::numeric_limits<int>::max());
  }
  return d;
}

TorchScriptDetector::TorchScriptDetector(const std::string& description_path, bool flip_test)
    : path_(description_path), description_(load_detector_description(description_path)), flip_test_(flip_test) {
  if (!fs::exists(description_.module_path))
    throw std::runtime_error(path_ + ": its module " + description_.module_path + " does not exist");
  try {
    module_ = torch_runtime().load(description_.module_path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(description_.module_path + ": not a TorchScript module (" + e.what() + ")");
  }
}

TorchScriptDetector::~TorchScriptDetector() = default;
TorchScriptDetector::TorchScriptDetector(TorchScriptDetector&&) noexcept = default;
TorchScriptDetector& TorchScriptDetector::operator=(TorchScriptDetector&&) noexcept = default;

DetectorOutput TorchScriptDetector::run_once(const cv::Mat& crop_rgb) const {
  const DetectorDescription& d = description_;
  std::vector<std::optional<FloatTensor>> out;
  try {
    out = module_->forward(network_input({crop_rgb}, d.input, d.mean, d.stddev));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path_ + ": the network failed on a " + std::to_string(d.input.width) +
                             "x" + std::to_string(d.input.height) + " input (" + e.what() + ")");
  }
  const auto element = [&](int i) -> const FloatTensor& {
    if (i < static_cast<int>(out.size()) && out[static_cast<size_t>(i)]) return *out[static_cast<size_t>(i)];
    throw std::runtime_error(path_ + ": the network's output " + std::to_string(i) +
                             " is not a tensor (its description expects one)");
  };
  const FloatTensor& maps = element(0);
  const int k = d.map_count();
  if (maps.shape != std::vector<int64_t>{1, k, d.output.height, d.output.width}) {
    std::string shape;
    for (int64_t s : maps.shape) shape += (shape.empty() ? "" : ", ") + std::to_string(s);
    throw std::runtime_error(path_ + ": the network gives maps of shape [" + shape +
                             "], its description says [1, " + std::to_string(k) + ", " +
                             std::to_string(d.output.height) + ", " + std::to_string(d.output.width) + "]");
  }
  for (float v : maps.values)
    if (!std::isfinite(v)) throw std::runtime_error(path_ + ": the network's maps hold NaN or infinite values");
  DetectorOutput result;
  result.maps.maps.resize(static_cast<size_t>(k));
  const size_t plane = static_cast<size_t>(d.output.area());
  for (int i = 0; i < k; ++i) {
    const cv::Mat view(d.output.height, d.output.width, CV_32F,
                       const_cast<float*>(maps.values.data() + static_cast<size_t>(i) * plane));
    result.maps.maps[static_cast<size_t>(d.order[static_cast<size_t>(i)])] = view.clone();
  }
  result.maps.map_to_image = covering_transform(d.output, crop_rgb.size());
  if (d.feature_output) {
    const FloatTensor& f = element(*d.feature_output);
    result.feature = Eigen::Map<const Eigen::VectorXf>(f.values.data(), static_cast<Eigen::Index>(f.values.size()));
  }
  return result;
}

DetectorOutput TorchScriptDetector::run(const cv::Mat& crop_rgb) const {
  if (crop_rgb.empty() || crop_rgb.type() != CV_8UC3)
    throw std::invalid_argument(path_ + ": the detector takes an RGB image (8 bits, 3 channels)");
  DetectorOutput result = run_once(crop_rgb);
  if (!flip_test_) return result;
  // The mirrored crop's map of landmark mirror[k], mirrored back, is a second look at k.
  cv::Mat mirrored;
  cv::flip(crop_rgb, mirrored, 1);
  const DetectorOutput other = run_once(mirrored);
  const int* mirror = description_.fp ? fp_mirror().data() : nfp_mirror().data();
  for (size_t k = 0; k < result.maps.maps.size(); ++k) {
    cv::Mat back;
    cv::flip(other.maps.maps[static_cast<size_t>(mirror[k])], back, 1);
    result.maps.maps[k] = 0.5f * (result.maps.maps[k] + back);
  }
  return result;  // the feature stays the unmirrored crop's: the references were built on such
}

}  // namespace shr
