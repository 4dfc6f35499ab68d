#include "shr/learn/feature_layer.h"

#include <torch/script.h>

#include <algorithm>
#include <map>
#include <stdexcept>

#include "detector_network.h"
#include "network_input.h"
#include "shr/common/atomic_file.h"
#include "shr/data/face_view.h"
#include "shr/detection/torchscript_detector.h"
#include "shr/model/weak_perspective.h"

namespace shr {

namespace {

int bin(float v, std::initializer_list<float> edges) {
  int b = 0;
  for (float e : edges) b += v >= e;
  return b;
}

}  // namespace

int pose_class(float yaw, float pitch, float roll) {
  return bin(yaw, {-45, -15, 15, 45}) * 9 + bin(pitch, {-10, 10}) * 3 + bin(roll, {-10, 10});
}

std::vector<int> pose_classes(const std::vector<Sample>& faces, const RegistrationModel& model) {
  std::vector<int> out;
  for (const Sample& s : faces) {
    try {
      const Eigen::Vector3f a = fit_weak_perspective(s.truth->fps, model.fps).angles();
      out.push_back(pose_class(a[0], a[1], a[2]));
    } catch (const std::exception&) {
      out.push_back(-1);
    }
  }
  return out;
}

double fisher_criterion(const std::vector<std::vector<float>>& x, const std::vector<int>& classes) {
  std::map<int, std::pair<Eigen::VectorXd, int>> sums;  // class -> (sum, count)
  Eigen::VectorXd total;
  int n = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    if (classes[i] < 0) continue;
    const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXf>(x[i].data(), x[i].size()).cast<double>();
    auto& [sum, count] = sums.try_emplace(classes[i], Eigen::VectorXd::Zero(v.size()), 0).first->second;
    sum += v, ++count;
    total = n ? Eigen::VectorXd(total + v) : v;
    ++n;
  }
  if (sums.size() < 2) throw std::invalid_argument("the LDA criterion needs faces of two pose classes or more");
  const Eigen::VectorXd mean = total / n;
  double between = 0, within = 0;
  for (const auto& [c, s] : sums) between += s.second * (s.first / s.second - mean).squaredNorm();
  for (size_t i = 0; i < x.size(); ++i) {
    if (classes[i] < 0) continue;
    const auto& s = sums.at(classes[i]);
    const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXf>(x[i].data(), x[i].size()).cast<double>();
    within += (v - s.first / s.second).squaredNorm();
  }
  return between / std::max(within, 1e-12);
}

FeatureLayerChoice choose_feature_layer(const std::string& description, const std::vector<Sample>& faces,
                                        const std::vector<int>& classes) {
  const DetectorDescription d = load_detector_description(description);
  torch::jit::Module m;
  try {
    m = torch::jit::load(d.module_path);
  } catch (const c10::Error& e) {
    throw std::runtime_error(d.module_path + ": not a TorchScript module (" + e.msg() + ")");
  }
  if (!m.find_method("features") || !m.hasattr("feature_layer"))
    throw std::runtime_error(description + ": not an FP-net of shr train-detector (no candidate layers)");
  m.eval();
  torch::NoGradGuard no_grad;
  std::vector<std::vector<std::vector<float>>> per_layer(detail::kFeatureLayers);
  for (const Sample& s : faces) {
    const torch::Tensor x =
        detail::network_input({face_view(s, d.input.width).image}, d.input, d.mean, d.stddev);
    const auto layers = m.run_method("features", x).toTensorList();
    for (int l = 0; l < detail::kFeatureLayers; ++l) {
      const torch::Tensor t = layers.get(l).flatten().contiguous();
      per_layer[l].emplace_back(t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
    }
  }
  FeatureLayerChoice choice;
  for (const auto& layer : per_layer) choice.criterion.push_back(fisher_criterion(layer, classes));
  choice.chosen = static_cast<int>(std::max_element(choice.criterion.begin(), choice.criterion.end()) -
                                   choice.criterion.begin());
  std::map<int, int> seen;
  for (int c : classes)
    if (c >= 0) ++seen[c], ++choice.faces;
  choice.classes = static_cast<int>(seen.size());
  m.setattr("feature_layer", choice.chosen);
  write_via_temporary_path(d.module_path, [&](const std::string& temporary) { m.save(temporary); });
  return choice;
}

}  // namespace shr
