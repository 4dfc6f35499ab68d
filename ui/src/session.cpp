#include "shr/ui/session.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "shr/ui/layers.h"
#include "shr/ui/review.h"

namespace shr::ui {

namespace {

using json = nlohmann::json;

constexpr const char* kFormat = "shr-session";
constexpr int kVersion = 1;

template <typename T>
void read(const json& doc, const char* field, T& into) {
  if (doc.contains(field)) into = doc.at(field).get<T>();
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
  Session s;
  ViewState& v = s.view;
  Layers& layers = v.layers;
  try {
    const json doc = json::parse(text);
    if (doc.value("format", "") != kFormat)
      throw std::runtime_error(what + ": not a session file (format is not \"shr-session\")");
    if (doc.at("version").get<int>() != kVersion)
      throw std::runtime_error(what + ": session version " + doc.at("version").dump() +
                               " is not supported");
    if (doc.contains("source")) {
      const json& src = doc.at("source");
      read(src, "dataset", s.dataset);
      read(src, "model", s.model);
      read(src, "landmarks", s.landmarks);
      read(src, "seed", s.seed);
      read(src, "references", s.references);
    }
    read(doc, "sample", v.nav.sample_index);
    read(doc, "move", v.nav.move);
    if (doc.contains("policy")) {
      const auto p = policy_kind_from_name(doc.at("policy").get<std::string>());
      if (!p) throw std::runtime_error(what + ": field 'policy' is not network, greedy or random");
      v.nav.policy = *p;
    }
    if (doc.contains("layers")) {
      const json& l = doc.at("layers");
      for (const LayerRow& row : layer_table()) read(l, row.session_key, layers.*row.shown);
      read(l, "map_index", layers.map_index);
      if (l.contains("map")) {
        const auto m = map_layer_from_name(l.at("map").get<std::string>());
        if (!m) throw std::runtime_error(what + ": field 'layers.map' names no map layer");
        layers.map = *m;
      }
    }
    if (doc.contains("inspect") && !doc.at("inspect").is_null()) {
      v.nav.inspect = landmark_from_name(doc.at("inspect").get<std::string>());
      if (!v.nav.inspect) throw std::runtime_error(what + ": field 'inspect' is not fp:K or nfp:K");
    }
    if (doc.contains("review")) {
      const json& r = doc.at("review");
      read(r, "table", v.review.table);
      read(r, "threshold", v.review.threshold);
      int metric = static_cast<int>(v.review.metric);
      read(r, "metric", metric);
      if (metric < 0 || metric >= kReviewMetrics)
        throw std::runtime_error(what + ": field 'review.metric' is not 0 to " +
                                 std::to_string(kReviewMetrics - 1));
      v.review.metric = static_cast<ReviewMetric>(metric);
    }
    if (doc.contains("opacity")) {
      const json& o = doc.at("opacity");
      read(o, "image", layers.image_opacity);
      read(o, "mesh", layers.mesh_opacity);
      read(o, "shaded", layers.shaded_opacity);
      read(o, "map", layers.map_opacity);
    }
    read(doc, "marker_size", layers.marker_size);
    if (doc.contains("camera")) {
      const json& c = doc.at("camera");
      read(c, "zoom", v.camera.zoom);
      if (c.contains("pan")) {
        const auto pan = c.at("pan").get<std::vector<float>>();
        if (pan.size() != 2) throw std::runtime_error(what + ": field 'camera.pan' is not [x, y]");
        v.camera.pan = {pan[0], pan[1]};
      }
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(what + ": malformed session (" + e.what() + ")");
  }
  if (v.nav.sample_index < 0 || v.nav.move < kMoveFpAll || !(v.camera.zoom > 0) ||
      layers.map_index < 0)
    throw std::runtime_error(what + ": sample, move, map index or zoom out of range");
  return s;
}

void save_session(const std::string& path, const Session& session) {
  std::ofstream out(path);
  if (!(out << session_json(session))) throw std::runtime_error(path + ": cannot write session");
}

Session load_session(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open session file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_session(text.str(), path);
}

}  // namespace shr::ui
