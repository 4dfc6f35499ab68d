#include "shr/registration/trace_io.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace shr {

namespace {

using nlohmann::json;

json points(const Eigen::Matrix2Xf& p) {
  json a = json::array();
  for (Eigen::Index i = 0; i < p.cols(); ++i) a.push_back({p(0, i), p(1, i)});
  return a;
}

Eigen::Matrix2Xf points(const json& j) {
  Eigen::Matrix2Xf p(2, static_cast<Eigen::Index>(j.size()));
  for (size_t i = 0; i < j.size(); ++i)
    p.col(static_cast<Eigen::Index>(i)) << j[i].at(0).get<float>(), j[i].at(1).get<float>();
  return p;
}

json pose(const WeakPerspective& p) {
  const Eigen::Vector3f a = p.angles();
  json r = json::array();
  for (int i = 0; i < 3; ++i) r.push_back({p.rotation(i, 0), p.rotation(i, 1), p.rotation(i, 2)});
  return {
      {"scale", p.scale}, {"rotation", r}, {"translation", {p.translation.x(), p.translation.y()}},
      {"yaw", a[0]},      {"pitch", a[1]}, {"roll", a[2]}};
}

WeakPerspective pose(const json& j) {
  WeakPerspective p;
  p.scale = j.at("scale").get<float>();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p.rotation(r, c) = j.at("rotation").at(r).at(c).get<float>();
  p.translation << j.at("translation").at(0).get<float>(), j.at("translation").at(1).get<float>();
  return p;
}

json score(const AlignmentScore& s) {
  return {{"s1", s.s1}, {"s2", s.s2}, {"s3", s.s3}, {"s", s.s}};
}

AlignmentScore score(const json& j) {
  return {j.at("s1").get<float>(), j.at("s2").get<float>(), j.at("s3").get<float>(),
          j.at("s").get<float>()};
}

json scored(const ScoredPose& p) {
  if (!p.valid) return {{"valid", false}};
  return {{"valid", true}, {"pose", pose(p.pose)}, {"score", score(p.score)}};
}

ScoredPose scored(const json& j) {
  ScoredPose p;
  p.valid = j.at("valid").get<bool>();
  if (p.valid) p.pose = pose(j.at("pose")), p.score = score(j.at("score"));
  return p;
}

}  // namespace

void write_trace(const std::string& path, const Trace& t) {
  json moves = json::array();
  for (const Move& m : t.moves) {
    moves.push_back({{"iteration", m.iteration},
                     {"sp", m.sp},
                     {"step", m.step},
                     {"state", std::vector<float>(m.state.data(), m.state.data() + m.state.size())},
                     {"probabilities", m.probabilities},
                     {"action", action_name(m.action)},
                     {"sp_positions", points(m.sp_positions)},
                     {"pose", pose(m.pose)},
                     {"score", score(m.score)},
                     {"reward", m.reward}});
  }
  json retrieved = json::array();
  for (const auto& r : t.init.retrieved) retrieved.push_back(points(r));
  const json doc = {{"format", "shr-trace"},
                    {"version", 1},
                    {"sample", t.sample_id},
                    {"policy", t.policy},
                    {"sp_fps", t.sp_fps},
                    {"detected_fps", points(t.detected_fps)},
                    {"visible", t.visible},
                    {"occlusion_ratio", t.occlusion_ratio},
                    {"f1", t.f1},
                    {"f2", t.f2},
                    {"init",
                     {{"method", t.init.method},
                      {"positions", points(t.init.positions)},
                      {"yaw", t.init.yaw},
                      {"retrieved", retrieved},
                      {"median", points(t.init.median)}}},
                    {"fp_all", scored(t.fp_all)},
                    {"fp_vis", scored(t.fp_vis)},
                    {"initial", scored(t.initial)},
                    {"moves", moves},
                    {"best_move", t.best_move},
                    {"best", scored(t.best)}};
  std::ofstream out(path);
  out << doc.dump() << '\n';
  if (!out) throw std::runtime_error(path + ": cannot write");
}

Trace read_trace(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the trace");
  const json doc = json::parse(in, nullptr, false);
  if (doc.is_discarded() || doc.value("format", "") != "shr-trace") {
    throw std::runtime_error(path + ": not a trace (format \"shr-trace\")");
  }
  Trace t;
  try {
    t.sample_id = doc.at("sample").get<std::string>();
    t.policy = doc.at("policy").get<std::string>();
    t.sp_fps = doc.at("sp_fps").get<std::vector<int>>();
    t.detected_fps = points(doc.at("detected_fps"));
    t.visible = doc.at("visible").get<std::array<bool, kNumFPs>>();
    t.occlusion_ratio = doc.at("occlusion_ratio").get<std::array<float, kNumFPs>>();
    t.f1 = doc.at("f1").get<std::array<float, kNumFPs>>();
    t.f2 = doc.at("f2").get<std::array<float, kNumFPs>>();
    const json& init = doc.at("init");
    t.init.method = init.at("method").get<std::string>();
    t.init.positions = points(init.at("positions"));
    t.init.yaw = init.at("yaw").get<float>();
    for (const auto& r : init.at("retrieved")) t.init.retrieved.push_back(points(r));
    t.init.median = points(init.at("median"));
    t.fp_all = scored(doc.at("fp_all"));
    t.fp_vis = scored(doc.at("fp_vis"));
    t.initial = scored(doc.at("initial"));
    for (const auto& j : doc.at("moves")) {
      Move m;
      m.iteration = j.at("iteration").get<int>();
      m.sp = j.at("sp").get<int>();
      m.step = j.at("step").get<int>();
      const auto state = j.at("state").get<std::vector<float>>();
      m.state =
          Eigen::Map<const Eigen::VectorXf>(state.data(), static_cast<Eigen::Index>(state.size()));
      m.probabilities = j.at("probabilities").get<std::array<float, kNumActions>>();
      const std::string a = j.at("action").get<std::string>();
      for (int k = 0; k < kNumActions; ++k) {
        if (a == action_name(static_cast<Action>(k))) m.action = static_cast<Action>(k);
      }
      m.sp_positions = points(j.at("sp_positions"));
      m.pose = pose(j.at("pose"));
      m.score = score(j.at("score"));
      m.reward = j.at("reward").get<float>();
      t.moves.push_back(std::move(m));
    }
    t.best_move = doc.at("best_move").get<int>();
    t.best = scored(doc.at("best"));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": malformed trace (" + e.what() + ")");
  }
  return t;
}

}  // namespace shr
