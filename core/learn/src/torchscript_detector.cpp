#include "shr/learn/torchscript_detector.h"

#include <ATen/Parallel.h>
#include <torch/script.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "network_input.h"
#include "shr/common/asset_dir.h"
#include "shr/common/json_file.h"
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

cv::Size positive_size(const JsonValue& j) {
  const int w = j.at("width").integer(), h = j.at("height").integer();
  if (w < 1 || h < 1 || w > 4096 || h > 4096) j.fail("must be 1 to 4096 pixels a side");
  return {w, h};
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

void torch_threads(int threads) { at::set_num_threads(std::max(1, threads)); }

namespace detail {

torch::Tensor network_input(const std::vector<cv::Mat>& rgb, const cv::Size& size,
                            const std::array<float, 3>& mean, const std::array<float, 3>& stddev) {
  torch::Tensor x = torch::empty({static_cast<int64_t>(rgb.size()), 3, size.height, size.width});
  for (size_t i = 0; i < rgb.size(); ++i) {
    cv::Mat resized = rgb[i], input;
    if (rgb[i].size() != size) cv::resize(rgb[i], resized, size, 0, 0, cv::INTER_AREA);
    resized.convertTo(input, CV_32FC3, 1.0 / 255.0);
    x[static_cast<int64_t>(i)] =
        torch::from_blob(input.data, {size.height, size.width, 3}, torch::kFloat32).permute({2, 0, 1});
  }
  for (int c = 0; c < 3; ++c) x.select(1, c).sub_(mean[c]).div_(stddev[c]);
  return x;
}

}  // namespace detail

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
  d.input = positive_size(input);
  d.mean = triple(input, "mean", 0.0f);
  d.stddev = triple(input, "std", 1.0f);
  for (float s : d.stddev)
    if (!(s > 0)) input.at("std").fail("must be positive");
  const JsonValue output = root.at("output");
  d.output = positive_size(output);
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
    d.feature_output = feature->integer();
    if (*d.feature_output < 1) feature->fail("must be 1 or more");
  }
  return d;
}

struct TorchScriptDetector::Module {
  torch::jit::script::Module module;
};

TorchScriptDetector::TorchScriptDetector(const std::string& description_path)
    : path_(description_path), description_(load_detector_description(description_path)) {
  if (!fs::exists(description_.module_path))
    throw std::runtime_error(path_ + ": its module " + description_.module_path + " does not exist");
  module_ = std::make_unique<Module>();
  try {
    module_->module = torch::jit::load(description_.module_path);
  } catch (const c10::Error& e) {
    throw std::runtime_error(description_.module_path + ": not a TorchScript module (" +
                             e.what_without_backtrace() + ")");
  }
  module_->module.eval();
}

TorchScriptDetector::~TorchScriptDetector() = default;
TorchScriptDetector::TorchScriptDetector(TorchScriptDetector&&) noexcept = default;
TorchScriptDetector& TorchScriptDetector::operator=(TorchScriptDetector&&) noexcept = default;

DetectorOutput TorchScriptDetector::run(const cv::Mat& crop_rgb) const {
  if (crop_rgb.empty() || crop_rgb.type() != CV_8UC3)
    throw std::invalid_argument(path_ + ": the detector takes an RGB image (8 bits, 3 channels)");
  const DetectorDescription& d = description_;
  const torch::Tensor x = detail::network_input({crop_rgb}, d.input, d.mean, d.stddev);

  torch::jit::IValue out;
  try {
    const torch::NoGradGuard no_grad;
    out = module_->module.forward({x});
  } catch (const c10::Error& e) {
    throw std::runtime_error(path_ + ": the network failed on a " + std::to_string(d.input.width) +
                             "x" + std::to_string(d.input.height) + " input (" +
                             e.what_without_backtrace() + ")");
  }
  const auto element = [&](int i) -> torch::Tensor {
    if (out.isTensor() && i == 0) return out.toTensor();
    if (out.isTuple() && i < static_cast<int>(out.toTuple()->elements().size()) &&
        out.toTuple()->elements()[static_cast<size_t>(i)].isTensor()) {
      return out.toTuple()->elements()[static_cast<size_t>(i)].toTensor();
    }
    throw std::runtime_error(path_ + ": the network's output " + std::to_string(i) +
                             " is not a tensor (its description expects one)");
  };
  const torch::Tensor maps = element(0).to(torch::kFloat32).contiguous();
  const int k = d.map_count();
  if (maps.dim() != 4 || maps.size(0) != 1 || maps.size(1) != k || maps.size(2) != d.output.height ||
      maps.size(3) != d.output.width) {
    std::string shape;
    for (int64_t s : maps.sizes()) shape += (shape.empty() ? "" : ", ") + std::to_string(s);
    throw std::runtime_error(path_ + ": the network gives maps of shape [" + shape +
                             "], its description says [1, " + std::to_string(k) + ", " +
                             std::to_string(d.output.height) + ", " + std::to_string(d.output.width) + "]");
  }
  if (!torch::isfinite(maps).all().item<bool>())
    throw std::runtime_error(path_ + ": the network's maps hold NaN or infinite values");
  DetectorOutput result;
  result.maps.maps.resize(static_cast<size_t>(k));
  for (int i = 0; i < k; ++i) {
    const cv::Mat view(d.output.height, d.output.width, CV_32F, maps[0][i].data_ptr<float>());
    result.maps.maps[static_cast<size_t>(d.order[static_cast<size_t>(i)])] = view.clone();
  }
  result.maps.map_to_image = covering_transform(d.output, crop_rgb.size());
  if (d.feature_output) {
    const torch::Tensor f = element(*d.feature_output).to(torch::kFloat32).flatten().contiguous();
    result.feature = Eigen::Map<const Eigen::VectorXf>(f.data_ptr<float>(), f.numel());
  }
  return result;
}

}  // namespace shr
