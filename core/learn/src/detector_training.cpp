#include "shr/learn/detector_training.h"

#include <torch/csrc/jit/runtime/graph_executor.h>
#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <stdexcept>

#include "data_parallel.h"
#include "detector_network.h"
#include "network_input.h"
#include "shr/common/atomic_file.h"
#include "shr/common/json_file.h"
#include "shr/common/parallel.h"
#include "shr/common/seed_mix.h"
#include "shr/common/tool_provenance.h"
#include "shr/detection/torchscript_detector.h"
#include "shr/model/landmark_layout.h"
#include "shr/data/map_peak.h"
#include "shr/registration/visibility.h"

namespace shr {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr float kMean = 0.5f, kStd = 0.25f;  // input normalisation, every channel
constexpr int kMapSize = kDefaultMapSize;

const Eigen::Matrix2Xf& landmarks(const FaceView& v, bool fp) { return fp ? v.fps : v.nfps; }

// The network's input for views.
torch::Tensor input_tensor(const std::vector<FaceView>& views) {
  std::vector<cv::Mat> images;
  for (const FaceView& v : views) images.push_back(v.image);
  const cv::Size size(detail::kNetworkInput, detail::kNetworkInput);
  return detail::network_input(images, size, {kMean, kMean, kMean}, {kStd, kStd, kStd});
}

// Gaussian heatmaps of `sigma` map pixels at each landmark, weaker and broader under an
// occluder: [n, K, 80, 80].
torch::Tensor target_tensor(const std::vector<FaceView>& views, const DetectorTrainingSettings& s) {
  const bool fp = s.fp;
  const int n = static_cast<int>(views.size()), k = fp ? kNumFPs : kNumNFPs;
  const Eigen::Matrix<float, 2, 3> to_view =
      covering_transform({kMapSize, kMapSize}, {detail::kNetworkInput, detail::kNetworkInput});
  torch::Tensor t = torch::zeros({n, k, kMapSize, kMapSize});
  auto a = t.accessor<float, 4>();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) {
      const bool hidden = fp ? views[i].fp_occluded[j] : views[i].nfp_occluded[j];
      const float sigma = hidden ? s.sigma * s.occluded_spread : s.sigma;
      const float peak = hidden ? s.occluded_amplitude : 1.0f;
      const float inv = 1.0f / (2 * sigma * sigma);
      const int reach = static_cast<int>(std::ceil(4 * sigma));
      const Eigen::Vector2f p = landmarks(views[i], fp).col(j);
      const float mx = (p.x() - to_view(0, 2)) / to_view(0, 0);
      const float my = (p.y() - to_view(1, 2)) / to_view(1, 1);
      const int cx = static_cast<int>(std::lround(mx)), cy = static_cast<int>(std::lround(my));
      for (int y = std::max(0, cy - reach); y <= std::min(kMapSize - 1, cy + reach); ++y)
        for (int x = std::max(0, cx - reach); x <= std::min(kMapSize - 1, cx + reach); ++x)
          a[i][j][y][x] = peak * std::exp(-((x - mx) * (x - mx) + (y - my) * (y - my)) * inv);
    }
  return t;
}

// Squared error summed over maps and pixels, the pixels near a landmark weighted up to
// kPeakWeight times: a peak covers ~0.1 % of its map, and an unweighted loss settles first on
// all-background maps, slowing the peaks' training (measured: no peak in two epochs).
constexpr float kPeakWeight = 10.0f;
torch::Tensor heatmap_loss(const torch::Tensor& out, const torch::Tensor& target) {
  return ((1 + (kPeakWeight - 1) * target) * (out - target).pow(2)).sum();
}

// Mean landmark error over ω of maps [n, K, 80, 80] against the views' samples, each map's
// peak decoded as registration decodes it (DARK at the targets' σ).
double view_nme(const torch::Tensor& maps, const std::vector<FaceView>& views,
                const std::vector<const Sample*>& samples, const DetectorTrainingSettings& s) {
  double sum = 0;
  const torch::Tensor m = maps.contiguous();
  for (size_t i = 0; i < views.size(); ++i) {
    ConfidenceMaps cm;
    cm.map_to_image = covering_transform({kMapSize, kMapSize},
                                         {detail::kNetworkInput, detail::kNetworkInput});
    for (int j = 0; j < m.size(1); ++j)
      cm.maps.push_back(cv::Mat(kMapSize, kMapSize, CV_32F, m[i][j].data_ptr<float>()).clone());
    const Eigen::Matrix2Xf in_view = map_peaks(cm, {PeakMethod::dark, s.sigma});
    const Eigen::Matrix<float, 2, 3>& back = views[i].view_to_image;
    const Eigen::Matrix2Xf predicted = (back.leftCols<2>() * in_view).colwise() + back.col(2);
    const Eigen::Matrix2Xf& truth = s.fp ? samples[i]->truth->fps : samples[i]->truth->nfps;
    sum += (predicted - truth).colwise().norm().mean() / std::max(1e-6f, samples[i]->omega());
  }
  return sum;
}

json settings_json(const DetectorTrainingSettings& s) {
  const AugmentationSettings& a = s.augmentation;
  return {{"net", s.fp ? "fp" : "nfp"},
          {"width", s.width},
          {"epochs", s.epochs},
          {"batch", s.batch},
          {"learning_rate", s.learning_rate},
          {"sigma", s.sigma},
          {"occluded_target", {s.occluded_amplitude, s.occluded_spread}},
          {"init", s.init},
          {"context", s.context},
          {"seed", s.seed},
          {"augmentation",
           {{"rotation", a.rotation},
            {"scale", a.scale},
            {"translation", a.translation},
            {"mirror", a.mirror},
            {"colour", a.colour},
            {"occlusion_probability", a.occlusion_probability},
            {"occlusion_level", {a.occlusion_level_min, a.occlusion_level_max}},
            {"occluder_patches", a.occluders.count},
            {"occluder_aspect_max", a.occluders.aspect_max}}}};
}

void write_text(const fs::path& path, const std::string& text) {
  write_file_atomically(path.string(), [&](std::ostream& out) { out << text; });
}

// The shr-detector description of an exported network, its TorchScript file `module`.
json description(bool fp, const std::string& module, const json& provenance) {
  json order = json::array();
  if (fp) for (const FpDefinition& d : fp_layout()) order.push_back(d.name);
  else for (const NfpDefinition& d : nfp_layout()) order.push_back(d.name);
  json d = {{"format", "shr-detector"},
            {"version", 1},
            {"net", fp ? "fp" : "nfp"},
            {"module", module},
            {"input",
             {{"width", detail::kNetworkInput},
              {"height", detail::kNetworkInput},
              {"mean", {kMean, kMean, kMean}},
              {"std", {kStd, kStd, kStd}}}},
            {"output", {{"width", kMapSize}, {"height", kMapSize}, {"order", order}}},
            {"provenance", with_tool_provenance(provenance)}};
  if (fp) d["feature_output"] = 1;
  return d;
}

void write_history(const fs::path& path, const std::vector<DetectorEpoch>& history) {
  std::ostringstream csv;
  csv << "epoch,train_loss,validation_loss,validation_nme,seconds\n";
  for (const DetectorEpoch& e : history)
    csv << e.epoch << ',' << e.train_loss << ',' << e.validation_loss << ',' << e.validation_nme
        << ',' << e.seconds << '\n';
  write_text(path, csv.str());
}

// JSON has no NaN: a figure without validation is null.
json nullable(double v) { return std::isnan(v) ? json(nullptr) : json(v); }
double from_nullable(const JsonValue& v) { return v.raw().is_null() ? std::nan("") : v.number(); }

json history_json(const std::vector<DetectorEpoch>& history) {
  json h = json::array();
  for (const DetectorEpoch& e : history)
    h.push_back({e.epoch, e.train_loss, nullable(e.validation_loss), nullable(e.validation_nme), e.seconds});
  return h;
}

std::vector<DetectorEpoch> history_from(const JsonValue& h) {
  std::vector<DetectorEpoch> out;
  for (const JsonValue& epoch : h.elements()) {
    const std::vector<JsonValue> e = epoch.elements(5);
    out.push_back({e[0].integer(), e[1].number(), from_nullable(e[2]), from_nullable(e[3]),
                   e[4].number()});
  }
  return out;
}

class Trainer {
 public:
  Trainer(const std::vector<Sample>& train, const std::vector<Sample>& validation,
          const DetectorTrainingSettings& s, const fs::path& out, const ProcessGroup& group)
      : train_(train), validation_faces_(validation.size()), s_(s), out_(out), group_(group) {
    for (size_t k = 0; k < validation.size(); ++k) {  // this rank's share
      if (!group.owns(k)) continue;
      validation_views_.push_back(face_view(validation[k], detail::kNetworkInput, s.context));
      validation_samples_.push_back(&validation[k]);
    }
  }

  std::vector<DetectorEpoch> run(bool resume, const DetectorTrainingProgress& progress) {
    torch::set_num_threads(s_.threads);
    // TorchScript's executor re-optimises a graph after its first runs, which changes the
    // arithmetic in the last bits: a resumed run would drift from an uninterrupted one.
    const torch::jit::GraphOptimizerEnabledGuard plain_interpreter(false);
    int first_epoch = 1;
    if (resume) first_epoch = load_checkpoint();
    else start();
    same_start_on_every_rank(first_epoch);
    for (int epoch = first_epoch; epoch <= s_.epochs; ++epoch) {
      const auto t0 = std::chrono::steady_clock::now();
      DetectorEpoch e;
      e.epoch = epoch;
      e.train_loss = train_epoch(epoch, progress);
      validate(e);
      e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      history_.push_back(e);
      if (group_.writes()) {
        if (is_best(e)) export_network();
        save_checkpoint(epoch);
      }
      if (progress.epoch) progress.epoch(e);
    }
    if (group_.writes() && !fs::exists(out_ / (detector_stem(s_.fp) + ".json"))) export_network();
    return history_;
  }

 private:
  void start() {
    if (s_.init.empty()) {
      net_ = s_.fp ? detail::make_fp_net(s_.width, s_.seed) : detail::make_nfp_net(s_.width, s_.seed);
    } else {
      // The description shr train-detector wrote, or the module it names.
      const bool described = fs::path(s_.init).extension() == ".json";
      net_ = load_network(described ? load_detector_description(s_.init).module_path : s_.init);
      if (net_.hasattr("feature_layer") != s_.fp)
        throw std::invalid_argument(s_.init + ": not an " + std::string(s_.fp ? "FP" : "NFP") +
                                    "-net of shr train-detector");
    }
    make_optimizer();
  }

  std::vector<torch::Tensor> parameters() const {
    std::vector<torch::Tensor> p;
    for (const torch::Tensor& t : net_.parameters()) p.push_back(t);
    return p;
  }
  std::vector<torch::Tensor> buffers() const {
    std::vector<torch::Tensor> b;
    for (const torch::Tensor& t : net_.buffers()) b.push_back(t);
    return b;
  }

  // Every rank from rank 0's network and epoch: ranks that read different checkpoints would
  // train different networks.
  void same_start_on_every_rank(int first_epoch) {
    if (group_.size() == 1) return;
    float first = static_cast<float>(first_epoch);
    group_.broadcast(&first, 1, "comparing the ranks' checkpoints");
    if (first != static_cast<float>(first_epoch))
      throw std::runtime_error(group_.describe() + ": its checkpoint in " + out_.string() +
                               " continues at epoch " + std::to_string(first_epoch) +
                               ", rank 0's at epoch " + std::to_string(static_cast<int>(first)) +
                               ": every rank must see the same output folder (a shared file system)");
    detail::take_rank0_values(group_, parameters(), "taking rank 0's weights");
    detail::take_rank0_values(group_, buffers(), "taking rank 0's normalisation statistics");
  }

  static torch::jit::Module load_network(const std::string& path) {
    try {
      return torch::jit::load(path);
    } catch (const c10::Error& e) {
      throw std::runtime_error(path + ": not a TorchScript network (" + e.msg() + ")");
    }
  }

  void make_optimizer() {
    std::vector<torch::Tensor> params;
    for (torch::Tensor p : net_.parameters()) params.push_back(p.requires_grad_(true));
    optimizer_ = std::make_unique<torch::optim::Adam>(
        params, torch::optim::AdamOptions(s_.learning_rate));
  }

  float learning_rate(int epoch) const {
    const double t = s_.epochs > 1 ? (epoch - 1.0) / (s_.epochs - 1.0) : 0.0;
    const double floor = s_.learning_rate / 20.0;
    return static_cast<float>(floor + (s_.learning_rate - floor) * 0.5 * (1 + std::cos(M_PI * t)));
  }

  // One pass over the training set in this epoch's order; the mean loss per face. In a group,
  // each rank takes its share of every batch (its k-th face for k mod N = rank), and the
  // gradients of the batch's loss are summed over the ranks; batch normalisation sees the
  // rank's share (as DistributedDataParallel's does without SyncBatchNorm) and its running
  // statistics are averaged over the ranks after each step.
  double train_epoch(int epoch, const DetectorTrainingProgress& progress) {
    net_.train(true);
    for (auto& group : optimizer_->param_groups())
      static_cast<torch::optim::AdamOptions&>(group.options()).lr(learning_rate(epoch));
    const int n = static_cast<int>(train_.size());
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::mt19937_64 rng(seed_mix(s_.seed, epoch));
    std::shuffle(order.begin(), order.end(), rng);
    double sum = 0;
    for (int start = 0; start < n; start += s_.batch) {
      const int count = std::min(s_.batch, n - start);
      std::vector<int> mine;  // positions in the batch
      for (int i = 0; i < count; ++i)
        if (group_.owns(i)) mine.push_back(i);
      std::vector<FaceView> views(mine.size());
      parallel_for(static_cast<int>(mine.size()), s_.threads, [&](int v) {
        const int i = mine[v];
        const int k = order[start + i];
        const uint64_t seed = seed_mix(seed_mix(s_.seed, epoch), k);
        const Sample& texture = train_[(k + 1 + seed % (n > 1 ? n - 1 : 1)) % n];
        views[v] = augmented_face_view(train_[k], detail::kNetworkInput, s_.context,
                                       s_.augmentation, seed, texture.image);
      });
      optimizer_->zero_grad();
      std::vector<double> loss{0.0};  // the batch's, per face
      if (!views.empty()) {
        const torch::Tensor out = net_.run_method("raw", input_tensor(views)).toTensor();
        const torch::Tensor l = heatmap_loss(out, target_tensor(views, s_)) / count;
        l.backward();
        loss[0] = l.item<double>();
      }
      detail::sum_gradients(group_, parameters());
      optimizer_->step();
      detail::average(group_, buffers(), "averaging the normalisation statistics");
      group_.sum(loss, "summing the loss");
      sum += loss[0] * count;
      if (progress.batch) progress.batch(start + count, n, sum / (start + count));
    }
    return sum / n;
  }

  // On each rank's share of the validation faces, summed over the ranks.
  void validate(DetectorEpoch& e) {
    e.validation_loss = e.validation_nme = std::nan("");
    if (validation_faces_ == 0) return;
    net_.train(false);
    torch::NoGradGuard no_grad;
    std::vector<double> sums{0.0, 0.0};  // loss, NME
    double& loss = sums[0];
    double& nme = sums[1];
    const int n = static_cast<int>(validation_views_.size());
    for (int start = 0; start < n; start += s_.batch) {
      const int count = std::min(s_.batch, n - start);
      const std::vector<FaceView> views(validation_views_.begin() + start,
                                        validation_views_.begin() + start + count);
      const torch::Tensor out = net_.run_method("raw", input_tensor(views)).toTensor();
      loss += heatmap_loss(out, target_tensor(views, s_)).item<double>();
      nme += view_nme(out, views,
                      {validation_samples_.begin() + start, validation_samples_.begin() + start + count},
                      s_);
    }
    group_.sum(sums, "summing the validation figures");
    e.validation_loss = loss / validation_faces_;
    e.validation_nme = nme / validation_faces_;
  }

  bool is_best(const DetectorEpoch& e) const {
    if (std::isnan(e.validation_nme)) return e.epoch == s_.epochs;  // no validation: the last
    for (const DetectorEpoch& h : history_)
      if (h.epoch != e.epoch && h.validation_nme <= e.validation_nme) return false;
    return true;
  }

  json provenance() const {
    return {{"made_by", "shr train-detector"},
            {"settings", settings_json(s_)},
            {"training_faces", train_.size()},
            {"validation_faces", validation_faces_},
            {"processes", group_.size()},
            {"epoch", history_.back().epoch},
            {"validation_nme", nullable(history_.back().validation_nme)}};
  }

  void export_network() {
    net_.train(false);
    const std::string stem = detector_stem(s_.fp);
    // The module under a name of its own, then the description naming it: an export killed
    // half-way leaves the previous network and its description whole.
    const fs::path json_path = out_ / (stem + ".json");
    write_described_file(
        json_path.string(), ".pt", [&](const std::string& temporary) { net_.save(temporary); },
        [&](const std::string& module) {
          write_text(json_path, description(s_.fp, module, provenance()).dump(2) + "\n");
        });
  }

  void save_checkpoint(int epoch) {
    write_folder_atomically((out_ / "checkpoint").string(), [&](const std::string& staging) {
      const fs::path dir(staging);
      net_.save((dir / "net.pt").string());
      torch::save(*optimizer_, (dir / "optimizer.pt").string());
      write_text(dir / "state.json", json{{"epoch", epoch},
                                          {"settings", settings_json(s_)},
                                          {"history", history_json(history_)}}
                                         .dump(2));
    });
    write_history(out_ / "training.csv", history_);
  }

  // The epoch to continue from.
  int load_checkpoint() {
    const fs::path dir = out_ / "checkpoint";
    const std::string state_path = (dir / "state.json").string();
    if (!fs::is_regular_file(state_path))
      throw std::runtime_error(state_path + ": no checkpoint to resume from");
    const JsonDocument state = read_json_file(state_path, "the checkpoint");
    const JsonValue root = state.root();
    const JsonValue settings = root.at("settings");
    if (!settings.raw().is_object()) settings.fail("is not an object");
    json now = settings_json(s_), then = settings.raw();
    now.erase("epochs"), then.erase("epochs");  // a run may be given more epochs
    if (now != then)
      throw std::invalid_argument(state_path +
                                  ": the checkpoint was made with other settings: " + then.dump());
    // Read before anything changes: a malformed state leaves the trainer as it was.
    const std::vector<DetectorEpoch> history = history_from(root.at("history"));
    const int epoch = root.at("epoch").integer();
    net_ = load_network((dir / "net.pt").string());
    make_optimizer();
    try {
      torch::load(*optimizer_, (dir / "optimizer.pt").string());
    } catch (const c10::Error& e) {
      throw std::runtime_error(dir.string() + ": the checkpoint does not load: " + e.msg());
    }
    history_ = history;
    return epoch + 1;
  }

  const std::vector<Sample>& train_;
  size_t validation_faces_;  // the group's; the views and samples are this rank's
  std::vector<FaceView> validation_views_;
  std::vector<const Sample*> validation_samples_;
  DetectorTrainingSettings s_;
  fs::path out_;
  const ProcessGroup& group_;
  torch::jit::Module net_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  std::vector<DetectorEpoch> history_;
};

}  // namespace

std::string detector_stem(bool fp) { return fp ? "fp_net" : "nfp_net"; }

std::vector<DetectorEpoch> train_detector(const std::vector<Sample>& train,
                                          const std::vector<Sample>& validation,
                                          const DetectorTrainingSettings& settings,
                                          const std::string& out_dir, bool resume,
                                          const DetectorTrainingProgress& progress,
                                          const ProcessGroup* group) {
  if (train.empty()) throw std::invalid_argument("no training faces");
  if (settings.epochs < 1 || settings.batch < 1 || settings.width < 1 || !(settings.sigma > 0))
    throw std::invalid_argument("epochs, batch, width and sigma must be positive");
  for (const Sample& s : train) face_view(s, detail::kNetworkInput, settings.context);  // checks
  const ProcessGroup& g = ProcessGroup::or_alone(group);
  if (g.writes()) fs::create_directories(out_dir);
  Trainer trainer(train, validation, settings, out_dir, g);
  return trainer.run(resume, progress);
}

}  // namespace shr
