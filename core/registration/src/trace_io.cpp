#include "shr/registration/trace_io.h"

#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

#include "shr/common/json_file.h"
#include "shr/common/limits.h"

namespace shr {

namespace {

using nlohmann::json;

json points(const Eigen::Matrix2Xf& p) {
  json a = json::array();
  for (Eigen::Index i = 0; i < p.cols(); ++i) a.push_back({p(0, i), p(1, i)});
  return a;
}

json pose(const WeakPerspective& p) {
  const Eigen::Vector3f a = p.angles();
  json r = json::array();
  for (int i = 0; i < 3; ++i) r.push_back({p.rotation(i, 0), p.rotation(i, 1), p.rotation(i, 2)});
  return {
      {"scale", p.scale}, {"rotation", r}, {"translation", {p.translation.x(), p.translation.y()}},
      {"yaw", a[0]},      {"pitch", a[1]}, {"roll", a[2]}};
}

WeakPerspective pose(const JsonValue& j) {
  WeakPerspective p;
  p.scale = j.at("scale").real();
  p.rotation = j.at("rotation").rotation();
  p.translation = j.at("translation").vector(2);
  return p;
}

json score(const AlignmentScore& s) {
  return {{"s1", s.s1}, {"s2", s.s2}, {"s3", s.s3}, {"s", s.s}};
}

AlignmentScore score(const JsonValue& j) {
  return {j.at("s1").real(), j.at("s2").real(), j.at("s3").real(), j.at("s").real()};
}

// Flags written only when true: older traces read the same.
bool flag(const JsonValue& j, std::string_view key) { return j.has(key) && j.at(key).boolean(); }

json scored(const ScoredPose& p) {
  json j = {{"valid", p.valid}};
  if (p.valid) j["pose"] = pose(p.pose), j["score"] = score(p.score);
  if (p.fallback) j["fallback"] = true;
  if (p.degenerate) j["degenerate"] = true;
  return j;
}

ScoredPose scored(const JsonValue& j) {
  ScoredPose p;
  p.valid = j.at("valid").boolean();
  if (p.valid) p.pose = pose(j.at("pose")), p.score = score(j.at("score"));
  p.fallback = flag(j, "fallback");
  p.degenerate = flag(j, "degenerate");
  return p;
}

// A skipped move has no pose and its s and reward are -inf, which JSON cannot hold: it is
// written without them.
json move_entry(const Move& m) {
  json j = {{"iteration", m.iteration},
            {"sp", m.sp},
            {"step", m.step},
            {"state", std::vector<float>(m.state.data(), m.state.data() + m.state.size())},
            {"probabilities", m.probabilities},
            {"action", action_name(m.action)},
            {"sp_positions", points(m.sp_positions)}};
  if (m.skipped) {
    j["skipped"] = true;
  } else {
    j["pose"] = pose(m.pose), j["score"] = score(m.score), j["reward"] = m.reward;
  }
  return j;
}

Action action(const JsonValue& j) {
  const std::string a = j.text();
  for (int k = 0; k < kNumActions; ++k) {
    if (a == action_name(static_cast<Action>(k))) return static_cast<Action>(k);
  }
  j.fail("is not an action (up, down, left or right)");
}

}  // namespace

void write_trace(const std::string& path, const Trace& t) {
  json moves = json::array();
  for (const Move& m : t.moves) moves.push_back(move_entry(m));
  json retrieved = json::array();
  for (const auto& r : t.init.retrieved) retrieved.push_back(points(r));
  json doc = {{"format", "shr-trace"},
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
  if (t.shape) {
    const auto values = [](const Eigen::VectorXf& v) { return std::vector<float>(v.data(), v.data() + v.size()); };
    doc["shape"] = {{"identity", values(t.shape->identity)},
                    {"expression", values(t.shape->expression)},
                    {"pose", pose(t.shape->pose)},
                    {"fps", points(t.shape->fps)}};
  }
  write_json_file(path, doc);
}

Trace read_trace(const std::string& path) {
  const JsonDocument doc = read_json_file(path, "the trace");
  const JsonValue root = doc.root();
  check_format(root, "shr-trace", 1);
  Trace t;
  t.sample_id = root.at("sample").text();
  t.policy = root.at("policy").text();
  t.sp_fps = root.at("sp_fps").integers();
  t.detected_fps = root.at("detected_fps").points();
  t.visible = root.at("visible").booleans<kNumFPs>();
  t.occlusion_ratio = root.at("occlusion_ratio").reals<kNumFPs>();
  t.f1 = root.at("f1").reals<kNumFPs>();
  t.f2 = root.at("f2").reals<kNumFPs>();
  const JsonValue init = root.at("init");
  t.init.method = init.at("method").text();
  t.init.positions = init.at("positions").points();
  t.init.yaw = init.at("yaw").real();
  for (const JsonValue& r : init.at("retrieved").elements()) t.init.retrieved.push_back(r.points());
  t.init.median = init.at("median").points();
  t.fp_all = scored(root.at("fp_all"));
  t.fp_vis = scored(root.at("fp_vis"));
  t.initial = scored(root.at("initial"));
  for (const JsonValue& j : root.at("moves").elements_at_most(limits::kMaxTraceMoves)) {
    Move m;
    m.iteration = j.at("iteration").integer();
    m.sp = j.at("sp").integer(0, static_cast<int>(t.sp_fps.size()) - 1);  // an index into sp_fps
    m.step = j.at("step").integer();
    m.state = j.at("state").vector();
    m.probabilities = j.at("probabilities").reals<kNumActions>();
    m.action = action(j.at("action"));
    m.sp_positions = j.at("sp_positions").points();
    m.skipped = flag(j, "skipped");
    if (m.skipped) {
      m.score.s = m.reward = -std::numeric_limits<float>::infinity();
    } else {
      m.pose = pose(j.at("pose"));
      m.score = score(j.at("score"));
      m.reward = j.at("reward").real();
    }
    t.moves.push_back(std::move(m));
  }
  t.best_move = root.at("best_move").integer(-1, static_cast<int>(t.moves.size()) - 1);  // indexes moves
  t.best = scored(root.at("best"));
  if (const auto j = root.find("shape")) {
    t.shape = RegisteredShape{j->at("identity").vector(), j->at("expression").vector(),
                              pose(j->at("pose")), j->at("fps").points()};
  }
  return t;
}

}  // namespace shr
