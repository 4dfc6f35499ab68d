#include "shr/ui/session.h"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "shr/common/atomic_file.h"
#include "shr/common/input_file.h"
#include "shr/common/limits.h"
#include "shr/common/json_file.h"
#include "shr/ui/layers.h"
#include "shr/ui/review.h"

namespace shr::ui {

namespace {

using json = nlohmann::json;

constexpr const char* kFormat = "shr-session";
constexpr int kVersion = 1;

// The synthetic world's seed, a uint64 (JsonValue's whole numbers are ints).
uint64_t seed_of(const JsonValue& v) {
  if (!v.raw().is_number_unsigned()) v.fail("is not a whole number of 0 or more");
  return v.raw().get<uint64_t>();
}

// The generator settings the panel edits: the fixed pose (null: drawn at random) and the
// occlusion levels.
json generator_json(const SynthConfig& c) {
  const json pose = c.pose.fixed ? json{(*c.pose.fixed)[0], (*c.pose.fixed)[1], (*c.pose.fixed)[2]}
                                 : json(nullptr);
  return {{"pose", pose}, {"occlusion_levels", c.occlusion_levels}};
}

void read_generator(const JsonValue& g, SynthConfig& c) {
  if (const auto pose = g.find("pose")) {
    if (pose->raw().is_null()) {
      c.pose.fixed.reset();
    } else {
      const std::vector<float> ypr = pose->reals(3);
      c.pose.fixed = Eigen::Vector3f(ypr[0], ypr[1], ypr[2]);
    }
  }
  if (const auto levels = g.find("occlusion_levels")) {
    const std::vector<float> l = levels->reals();
    if (l.empty()) levels->fail("is empty");
    c.occlusion_levels = l;
  }
  try {
    validate(c);
  } catch (const std::invalid_argument& e) {
    g.fail(std::string("holds a setting out of range (") + e.what() + ")");
  }
}

}  // namespace

std::string session_json(const Session& s) {
  const ViewState& v = s.view;
  const Layers& l = v.layers;
  json layers = {{"map", map_layer_name(l.map)}, {"map_index", l.map_index}};
  for (const LayerRow& row : layer_table()) layers[row.session_key] = l.*row.shown;
  const json doc = {
      {"format", kFormat},
      {"version", kVersion},
      {"source", {{"dataset", s.dataset}, {"model", s.model}, {"landmarks", s.landmarks},
                  {"seed", s.seed}, {"references", s.references}}},
      {"generator", generator_json(s.generator)},
      {"sample", v.nav.sample_index},
      {"move", v.nav.move},
      {"policy", policy_kind_name(v.nav.policy)},
      {"layers", layers},
      {"inspect", v.nav.inspect ? json(landmark_name(*v.nav.inspect)) : json(nullptr)},
      {"review", {{"table", v.review.table}, {"metric", static_cast<int>(v.review.metric)},
                  {"threshold", v.review.threshold}}},
      {"opacity", {{"image", l.image_opacity}, {"mesh", l.mesh_opacity},
                   {"shaded", l.shaded_opacity}, {"map", l.map_opacity}}},
      {"marker_size", l.marker_size},
      {"camera", {{"zoom", v.camera.zoom}, {"pan", {v.camera.pan.x(), v.camera.pan.y()}}}}};
  return doc.dump(1) + "\n";
}

Session parse_session(const std::string& text, const std::string& what) {
  // Parsed here rather than by parse_json: a file that is no JSON is a "malformed session",
  // as sessions have always said.
  json parsed;
  try {
    parsed = json::parse(text);
  } catch (const json::exception& e) {
    throw std::runtime_error(what + ": malformed session (" + e.what() + ")");
  }
  const JsonDocument document(std::move(parsed), what);
  const JsonValue root = document.root();
  if (root.text_or("format", "") != kFormat)
    root.fail("not a session file (format is not \"shr-session\")");
  check_format(root, kFormat, kVersion);

  Session s;
  if (const auto source = root.find("source")) {
    s.dataset = source->text_or("dataset", s.dataset);
    s.model = source->text_or("model", s.model);
    s.landmarks = source->text_or("landmarks", s.landmarks);
    if (const auto seed = source->find("seed")) s.seed = seed_of(*seed);
    s.references = source->text_or("references", s.references);
  }
  if (const auto generator = root.find("generator")) read_generator(*generator, s.generator);
  Navigation& nav = s.view.nav;
  nav.sample_index = root.integer_or("sample", nav.sample_index);
  nav.move = root.integer_or("move", nav.move);
  if (const auto policy = root.find("policy")) {
    const auto p = policy_kind_from_name(policy->text());
    if (!p) policy->fail("is not network, greedy or random");
    nav.policy = *p;
  }
  Layers& layers = s.view.layers;
  if (const auto l = root.find("layers")) {
    for (const LayerRow& row : layer_table())
      layers.*row.shown = l->boolean_or(row.session_key, layers.*row.shown);
    layers.map_index = l->integer_or("map_index", layers.map_index);
    if (const auto map = l->find("map")) {
      const auto m = map_layer_from_name(map->text());
      if (!m) map->fail("names no map layer");
      layers.map = *m;
    }
  }
  if (const auto inspect = root.find("inspect"); inspect && !inspect->raw().is_null()) {
    nav.inspect = landmark_from_name(inspect->text());
    if (!nav.inspect) inspect->fail("is not fp:K or nfp:K");
  }
  if (const auto r = root.find("review")) {
    ReviewSettings& review = s.view.review;
    review.table = r->boolean_or("table", review.table);
    review.threshold = r->real_or("threshold", review.threshold);
    if (const auto metric = r->find("metric")) {
      const int m = metric->integer();
      if (m < 0 || m >= kReviewMetrics)
        metric->fail("is not 0 to " + std::to_string(kReviewMetrics - 1));
      review.metric = static_cast<ReviewMetric>(m);
    }
  }
  if (const auto o = root.find("opacity")) {
    layers.image_opacity = o->real_or("image", layers.image_opacity);
    layers.mesh_opacity = o->real_or("mesh", layers.mesh_opacity);
    layers.shaded_opacity = o->real_or("shaded", layers.shaded_opacity);
    layers.map_opacity = o->real_or("map", layers.map_opacity);
  }
  layers.marker_size = root.real_or("marker_size", layers.marker_size);
  Camera& camera = s.view.camera;
  if (const auto c = root.find("camera")) {
    camera.zoom = c->real_or("zoom", camera.zoom);
    if (const auto pan = c->find("pan")) {
      const std::vector<float> xy = pan->reals(2);
      camera.pan = {xy[0], xy[1]};
    }
  }
  if (nav.sample_index < 0 || nav.move < kMoveFpAll || !(camera.zoom > 0) || layers.map_index < 0)
    throw std::runtime_error(what + ": sample, move, map index or zoom out of range");
  return s;
}

void save_session(const std::string& path, const Session& session) {
  write_file_atomically(path, [&](std::ostream& out) { out << session_json(session); });
}

Session load_session(const std::string& path) {
  const std::optional<std::string> text = read_input_file(path, limits::kMaxJsonFileBytes, "a JSON file");
  if (!text) throw std::runtime_error(path + ": cannot open session file");
  return parse_session(*text, path);
}

}  // namespace shr::ui
