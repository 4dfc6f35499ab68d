#include "shr/ui/scene.h"

#include <algorithm>
#include <memory>

#include "shr/metrics.h"
#include "shr/refinement.h"

namespace shr::ui {

const char* policy_choice_name(PolicyChoice choice) {
  switch (choice) {
    case PolicyChoice::Network:
      return "network";
    case PolicyChoice::Greedy:
      return "greedy";
    case PolicyChoice::Random:
      return "random";
  }
  return "?";
}

std::optional<PolicyChoice> policy_choice_from_name(const std::string& name) {
  for (PolicyChoice c : {PolicyChoice::Network, PolicyChoice::Greedy, PolicyChoice::Random}) {
    if (name == policy_choice_name(c)) return c;
  }
  return std::nullopt;
}

Engine Engine::shipped() {
  Engine e;
  try {
    e.visibility = default_visibility_model();
  } catch (const std::exception&) {
  }
  try {
    e.networks = load_policy_set(default_policy_path());
  } catch (const std::exception&) {
  }
  return e;
}

std::unique_ptr<Policy> Engine::make_policy() const {
  if (policy == PolicyChoice::Random) return std::make_unique<RandomPolicy>();
  if (policy == PolicyChoice::Network && networks)
    return std::make_unique<NetworkPolicy>(*networks, default_sp_fps());
  return std::make_unique<GreedyPolicy>();
}

Scene make_scene(Sample sample, const FaceModel* model, const Engine& engine) {
  Scene scene;
  const auto& truth = sample.truth;
  if (model && engine.visibility && sample.fp_maps && sample.nfp_maps) {
    Registration r;
    r.model = model;
    r.vertices = truth ? model->shape(truth->identity, truth->expression) : model->mean;
    try {
      const RegistrationModel registered(*model, r.vertices);
      r.trace = refine({sample, registered, *engine.visibility}, *engine.make_policy());
      if (truth && truth->pose) {
        const float omega = sample.omega();
        for (int m = kMoveFpAll; m <= kMoveInitial; ++m) {
          const ScoredPose& p = reference_hypothesis(r.trace, m);
          if (p.valid) r.reference_nrme[m - kMoveFpAll] = nrme(registered, p.pose, *truth, omega);
        }
        for (const Move& m : r.trace.moves) r.nrme.push_back(nrme(registered, m.pose, *truth, omega));
      }
      scene.registration = std::move(r);
    } catch (const std::exception& e) {
      scene.note = std::string("no registration: ") + e.what();
    }
  }
  if (model && truth && truth->pose) {
    MeshOverlay mesh;
    mesh.model_name = model->name;
    mesh.vertex_count = model->vertex_count();
    mesh.triangles = model->triangles;
    mesh.projected = project_model(*model, model->shape(truth->identity, truth->expression),
                                   truth->pose->camera);
    scene.mesh = std::move(mesh);
  } else if (!truth || !truth->pose) {
    scene.note = "no mesh: the sample has no true pose";
  }
  if (!scene.registration && scene.note.empty()) {
    scene.note = !sample.fp_maps || !sample.nfp_maps
                     ? "no registration: the sample has no maps"
                     : "no registration: the visibility model (assets/visibility) did not load";
  }
  scene.sample = std::move(sample);
  return scene;
}

const ScoredPose& reference_hypothesis(const Trace& t, int move) {
  if (move == kMoveFpAll) return t.fp_all;
  if (move == kMoveFpVis) return t.fp_vis;
  return t.initial;
}

const char* reference_name(int move) {
  if (move == kMoveFpAll) return "FP(All)";
  if (move == kMoveFpVis) return "FP(Vis)";
  return "initial";
}

HypothesisOverlay hypothesis_at(const Registration& r, int move) {
  const Trace& t = r.trace;
  move = std::clamp(move, kMoveFpAll, static_cast<int>(t.moves.size()) - 1);
  if (move < kMoveInitial && !reference_hypothesis(t, move).valid) move = kMoveInitial;
  HypothesisOverlay h;
  if (move < 0) {
    const ScoredPose& ref = reference_hypothesis(t, move);
    h.projected = project_model(*r.model, r.vertices, ref.pose);
    h.sps = move == kMoveInitial ? t.init.positions : Eigen::Matrix2Xf(2, 0);
    h.score = ref.score;
    return h;
  }
  h.projected = project_model(*r.model, r.vertices, t.moves[move].pose);
  h.sps = t.moves[move].sp_positions;
  h.score = t.moves[move].score;
  {
    const int sp = t.moves[move].sp, first = move - (t.moves[move].step - 1);
    h.sp_path.resize(2, move - first + 1);
    for (int i = first; i <= move; ++i) h.sp_path.col(i - first) = t.moves[i].sp_positions.col(sp);
  }
  return h;
}

std::optional<MapLayer> map_layer_from_name(const std::string& name) {
  for (int i = 0; i < 6; ++i) {
    if (name == map_layer_name(static_cast<MapLayer>(i))) return static_cast<MapLayer>(i);
  }
  return std::nullopt;
}

const char* map_layer_name(MapLayer layer) {
  switch (layer) {
    case MapLayer::None:
      return "none";
    case MapLayer::Fp:
      return "fp";
    case MapLayer::Nfp:
      return "nfp";
    case MapLayer::FpMax:
      return "fp-all";
    case MapLayer::NfpMax:
      return "nfp-all";
    case MapLayer::NfpSum:
      return "nfp-sum";
  }
  return "none";
}

MapView select_map(const Sample& sample, MapLayer layer, int index) {
  const bool fp = layer == MapLayer::Fp || layer == MapLayer::FpMax;
  const auto& maps = fp ? sample.fp_maps : sample.nfp_maps;
  if (layer == MapLayer::None || !maps || maps->count() == 0) return {};
  MapView v;
  v.map_to_image = maps->map_to_image;
  switch (layer) {
    case MapLayer::Fp:
    case MapLayer::Nfp: {
      const int k = std::clamp(index, 0, maps->count() - 1);
      v.values = maps->maps[k];
      v.label = std::string(fp ? "H_a " : "H_b ") + std::to_string(k) + " " +
                std::string(fp ? fp_layout()[k].name : nfp_layout()[k].name);
      break;
    }
    case MapLayer::FpMax:
      v.values = maps->maximum(), v.label = "H_a, all (maximum)";
      break;
    case MapLayer::NfpMax:
      v.values = maps->maximum(), v.label = "H_b, all (maximum)";
      break;
    case MapLayer::NfpSum:
      v.values = maps->sum(), v.label = "H_b sum (the paper's H_b^S)";
      break;
    case MapLayer::None:
      break;
  }
  return v;
}

Viewport image_viewport(const ViewState& view, int framebuffer_width, int framebuffer_height) {
  const int left = view.show_panels ? std::min(kPanelWidth, framebuffer_width / 2) : 0;
  return {left, 0, std::max(1, framebuffer_width - left), std::max(1, framebuffer_height)};
}

Eigen::Matrix3f image_to_framebuffer(const cv::Size& image, const ViewState& view,
                                     int framebuffer_width, int framebuffer_height) {
  const Viewport vp = image_viewport(view, framebuffer_width, framebuffer_height);
  const float fit = std::min(static_cast<float>(vp.width) / std::max(image.width, 1),
                             static_cast<float>(vp.height) / std::max(image.height, 1));
  const float s = fit * view.zoom;
  const Eigen::Vector2f image_centre(0.5f * (image.width - 1), 0.5f * (image.height - 1));
  const Eigen::Vector2f view_centre(vp.x + 0.5f * vp.width, vp.y + 0.5f * vp.height);
  const Eigen::Vector2f t = view_centre + view.pan - s * image_centre;
  Eigen::Matrix3f m;
  m << s, 0, t.x(), 0, s, t.y(), 0, 0, 1;
  return m;
}

}  // namespace shr::ui
