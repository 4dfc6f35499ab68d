#include "shr/ui/scene.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "shr/evaluation/metrics.h"

namespace shr::ui {

std::shared_ptr<const RegistrationSetup> shipped_setup() {
  static const auto setup = std::make_shared<const RegistrationSetup>();
  return setup;
}

namespace {

float largest_value(const std::vector<cv::Mat>& maps) {
  double largest = 1e-6;
  for (const cv::Mat& m : maps) {
    double hi = 0;
    cv::minMaxLoc(m, nullptr, &hi);
    largest = std::max(largest, hi);
  }
  return static_cast<float>(largest);
}

}  // namespace

Scene make_scene(Sample sample, const FaceModel* model, const FaceModel* true_model,
                 const Engine& engine) {
  Scene scene;
  const auto& truth = sample.truth;
  if (model && sample.fp_maps && sample.nfp_maps) {
    Registration r;
    try {
      const RegistrationSetup& setup = *engine.setup;
      const RegistrationModel& registered = r.registered.emplace(setup.model_for(sample, *model));
      r.params = setup.settings().params;
      r.step = r.params.step_fraction * sample.omega();
      r.maps = ScoreMaps::from(sample, r.params.blur);
      r.fp_max = largest_value(r.maps.fp.maps);
      r.nfp_max = largest_value({r.maps.nfp_sum});
      RegistrationInput input = setup.input_for(sample, registered);
      input.maps = &r.maps;  // blurred above, for the layers too
      r.visibility = &input.visibility;
      r.had_references = input.references != nullptr;
      r.trace = refine(input, *setup.make_policy(engine.policy, &sample), setup.settings().params);
      r.figures = evaluate(sample, registered, r.trace);
      scene.registration = std::move(r);
    } catch (const std::exception& e) {
      scene.note = std::string("no registration: ") + e.what();
    }
  }
  if (true_model && truth && truth->pose) {
    MeshOverlay mesh;
    mesh.model_name = true_model->name;
    mesh.vertex_count = true_model->vertex_count();
    mesh.shape = true_shape(sample, *true_model);
    mesh.triangles = true_model->triangles;
    mesh.pose = truth->pose->camera;
    mesh.projected = project_model(*true_model, mesh.shape, mesh.pose);
    scene.mesh = std::move(mesh);
  }
  if (!scene.registration && scene.note.empty() && (!sample.fp_maps || !sample.nfp_maps)) {
    scene.note = "no registration: the sample has no maps";
  }
  scene.sample = std::move(sample);
  return scene;
}

const ScoredPose& reference_hypothesis(const Trace& t, int move) {
  if (move == kMoveFpAll) return t.fp_all;
  if (move == kMoveFpVis) return t.fp_vis;
  return t.initial;
}

const HypothesisFigures& reference_figures(const Evaluation& e, int move) {
  if (move == kMoveFpAll) return e.fp_all;
  if (move == kMoveFpVis) return e.fp_vis;
  return e.initial;
}

const char* reference_name(int move) {
  if (move == kMoveFpAll) return "FP(All)";
  if (move == kMoveFpVis) return "FP(Vis)";
  return "initial";
}

namespace {

// τ's and s3's samples of a hypothesis at `pose` (core's), with the decisions `visible`.
void add_samples(HypothesisOverlay& h, const Registration& r, const WeakPerspective& pose,
                 const std::array<bool, kNumFPs>& visible) {
  const Hypothesis landmarks = project_hypothesis(*r.registered, pose);
  h.state = state_samples(r.maps, landmarks, visible);
  h.lines = {sample_line(r.maps, contour_line(landmarks.nfps)),
             sample_line(r.maps, nose_ridge_line(landmarks.nfps))};
  h.visible = visible;
  h.fp_max = r.fp_max, h.nfp_max = r.nfp_max;
  // The neighbourhood τ's pattern lies in (the paper's 14x14), corners in image pixels.
  const float half = 0.5f * kFpPatternSide;
  const Eigen::Vector2f corners[4] = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  h.patterns.resize(2, 4 * kNumFPs);
  for (int k = 0; k < kNumFPs; ++k) {
    const Eigen::Vector2f c = r.maps.fp.to_map(landmarks.fps.col(k));
    for (int i = 0; i < 4; ++i) h.patterns.col(4 * k + i) = r.maps.fp.to_image(c + corners[i]);
  }
}

}  // namespace

HypothesisOverlay hypothesis_at(const Registration& r, int move) {
  const Trace& t = r.trace;
  move = std::clamp(move, kMoveFpAll, static_cast<int>(t.moves.size()) - 1);
  if (move < kMoveInitial && !reference_hypothesis(t, move).valid) move = kMoveInitial;
  HypothesisOverlay h;
  if (move < 0) {
    const ScoredPose& ref = reference_hypothesis(t, move);
    h.pose = ref.pose;
    h.projected = project_model(*r.registered->model, r.registered->vertices, ref.pose);
    h.sps = move == kMoveInitial ? t.init.positions : Eigen::Matrix2Xf(2, 0);
    h.score = ref.score;
    add_samples(h, r, ref.pose, t.visible);
    return h;
  }
  const Move& m = t.moves[static_cast<size_t>(move)];
  h.sps = m.sp_positions;
  h.initial_sps = t.init.positions;
  h.score = m.score;
  const int first = move - (m.step - 1);
  h.sp_path.resize(2, move - first + 1);
  for (int i = first; i <= move; ++i)
    h.sp_path.col(i - first) = t.moves[static_cast<size_t>(i)].sp_positions.col(m.sp);
  h.valid = !m.skipped;
  if (m.skipped) return h;  // no pose to project: the panel says why
  h.pose = m.pose;
  h.projected = project_model(*r.registered->model, r.registered->vertices, m.pose);
  add_samples(h, r, m.pose, t.visible);
  const Eigen::Matrix2Xf before = positions_before(m, r.step);
  const HypothesisQuery query{t.sp_fps, before, t.detected_fps, t.visible, t.visible};
  h.move.emplace(HypothesisOverlay::MoveExplanation{
      m.sp, before.col(m.sp), m.action,
      move_alternatives(*r.registered, r.maps, {query, m.sp, r.step}, r.params.weights)});
  return h;
}

WhatIf what_if_from(const Registration& r, int move) {
  const Trace& t = r.trace;
  const bool is_move = move >= 0 && move < static_cast<int>(t.moves.size());
  return {move, is_move ? t.moves[static_cast<size_t>(move)].sp_positions : t.init.positions,
          t.visible};
}

HypothesisOverlay what_if_at(const Registration& r, const Sample& sample, const WhatIf& w) {
  const Trace& t = r.trace;
  const ScoredPose p = score_hypothesis(*r.registered, r.maps,
                                       {t.sp_fps, w.sps, t.detected_fps, w.visible, w.visible},
                                       r.params.weights);
  HypothesisOverlay h;
  h.sps = w.sps;
  h.initial_sps = t.init.positions;
  h.visible = w.visible;
  h.valid = p.valid;
  if (!p.valid) return h;  // nothing to project: the panel says why
  h.pose = p.pose;
  h.projected = project_model(*r.registered->model, r.registered->vertices, p.pose);
  h.score = p.score;
  add_samples(h, r, p.pose, w.visible);
  if (sample.truth && sample.truth->pose) h.nrme = nrme(*r.registered, p.pose, *sample.truth, sample.omega());
  return h;
}

std::string landmark_label(const LandmarkRef& l) {
  return std::string(l.fp ? "FP " : "NFP ") + std::to_string(l.index) + " " +
         std::string(l.fp ? fp_layout()[l.index].name : nfp_layout()[l.index].name);
}

std::string landmark_name(const LandmarkRef& l) {
  return (l.fp ? "fp:" : "nfp:") + std::to_string(l.index);
}

std::optional<LandmarkRef> landmark_from_name(const std::string& name) {
  const size_t colon = name.find(':');
  if (colon == std::string::npos) return std::nullopt;
  const std::string kind = name.substr(0, colon), number = name.substr(colon + 1);
  if ((kind != "fp" && kind != "nfp") || number.empty() ||
      number.find_first_not_of("0123456789") != std::string::npos || number.size() > 3) {
    return std::nullopt;
  }
  const LandmarkRef l{kind == "fp", std::stoi(number)};
  if (l.index >= (l.fp ? kNumFPs : kNumNFPs)) return std::nullopt;
  return l;
}

namespace {

// The column of `points` nearest `p` within `radius`, or -1.
int nearest_column(const Eigen::Matrix2Xf& points, const Eigen::Vector2f& p, float radius) {
  int best = -1;
  float best_d = radius;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const float d = (points.col(i) - p).norm();
    if (d <= best_d) best_d = d, best = static_cast<int>(i);
  }
  return best;
}

}  // namespace

std::optional<LandmarkRef> nearest_landmark(const HypothesisOverlay& h, const Eigen::Vector2f& p,
                                            float radius) {
  return nearest_landmark(h.projected.fps, h.projected.nfps, p, radius);
}

std::optional<LandmarkRef> nearest_landmark(const Eigen::Matrix2Xf& fps, const Eigen::Matrix2Xf& nfps,
                                            const Eigen::Vector2f& p, float radius) {
  const int fp = nearest_column(fps, p, radius);
  const int nfp = nearest_column(nfps, p, radius);
  if (fp < 0 && nfp < 0) return std::nullopt;
  if (nfp < 0 || (fp >= 0 && (fps.col(fp) - p).norm() <= (nfps.col(nfp) - p).norm())) {
    return LandmarkRef{true, fp};
  }
  return LandmarkRef{false, nfp};
}

int nearest_sp(const HypothesisOverlay& h, const Eigen::Vector2f& p, float radius) {
  return nearest_column(h.sps, p, radius);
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

MapView select_map(const Scene& scene, MapLayer layer, int index, bool blurred) {
  const Sample& sample = scene.sample;
  const bool fp = layer == MapLayer::Fp || layer == MapLayer::FpMax;
  const ScoreMaps* score = blurred && scene.registration ? &scene.registration->maps : nullptr;
  const auto& maps = fp ? sample.fp_maps : sample.nfp_maps;
  if (layer == MapLayer::None || !maps || maps->count() == 0) return {};
  MapView v;
  v.map_to_image = maps->map_to_image;
  const std::string as_scored = score ? ", blurred as scored" : "";
  switch (layer) {
    case MapLayer::Fp:
    case MapLayer::Nfp: {
      const int k = std::clamp(index, 0, maps->count() - 1);
      v.values = fp && score ? score->fp.maps[k] : maps->maps[k];
      v.label = std::string(fp ? "H_a " : "H_b ") + std::to_string(k) + " " +
                std::string(fp ? fp_layout()[k].name : nfp_layout()[k].name) +
                (fp ? as_scored : std::string());
      break;
    }
    case MapLayer::FpMax:
      v.values = score ? score->fp.maximum() : maps->maximum();
      v.label = "H_a, all (maximum)" + as_scored;
      break;
    case MapLayer::NfpMax:
      v.values = maps->maximum(), v.label = "H_b, all (maximum)";
      break;
    case MapLayer::NfpSum:
      v.values = score ? score->nfp_sum : maps->sum();
      v.label = "H_b sum (the paper's H_b^S)" + as_scored;
      break;
    case MapLayer::None:
      break;
  }
  return v;
}

}  // namespace shr::ui
