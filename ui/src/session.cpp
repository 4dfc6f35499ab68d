#include "shr/ui/session.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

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
  const json doc = {
      {"format", kFormat},
      {"version", kVersion},
      {"source", {{"dataset", s.dataset}, {"model", s.model}, {"landmarks", s.landmarks},
                  {"seed", s.seed}, {"references", s.references}}},
      {"sample", v.sample_index},
      {"move", v.move},
      {"policy", policy_kind_name(v.policy)},
      {"layers",
       {{"panels", v.show_panels}, {"help", v.show_help}, {"image", v.show_image}, {"mesh", v.show_mesh},
        {"shaded", v.show_shaded},
        {"landmarks", v.show_landmarks}, {"occluders", v.show_occluders},
        {"sps", v.show_hypothesis}, {"descriptors", v.show_descriptors},
        {"sampling_lines", v.show_sampling_lines}, {"retrieval", v.show_retrieval},
        {"map", map_layer_name(v.map_layer)}, {"map_index", v.map_index},
        {"map_blurred", v.map_blurred}}},
      {"inspect", v.inspect ? json(landmark_name(*v.inspect)) : json(nullptr)},
      {"review", {{"table", v.show_review}, {"metric", static_cast<int>(v.review_metric)},
                  {"threshold", v.review_threshold}}},
      {"opacity", {{"image", v.image_opacity}, {"mesh", v.mesh_opacity}, {"shaded", v.shaded_opacity},
                   {"map", v.map_opacity}}},
      {"marker_size", v.marker_size},
      {"camera", {{"zoom", v.zoom}, {"pan", {v.pan.x(), v.pan.y()}}}}};
  return doc.dump(1) + "\n";
}

Session parse_session(const std::string& text, const std::string& what) {
  Session s;
  ViewState& v = s.view;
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
    read(doc, "sample", v.sample_index);
    read(doc, "move", v.move);
    if (doc.contains("policy")) {
      const auto p = policy_kind_from_name(doc.at("policy").get<std::string>());
      if (!p) throw std::runtime_error(what + ": field 'policy' is not network, greedy or random");
      v.policy = *p;
    }
    if (doc.contains("layers")) {
      const json& l = doc.at("layers");
      read(l, "panels", v.show_panels);
      read(l, "help", v.show_help);
      read(l, "image", v.show_image);
      read(l, "mesh", v.show_mesh);
      read(l, "shaded", v.show_shaded);
      read(l, "landmarks", v.show_landmarks);
      read(l, "occluders", v.show_occluders);
      read(l, "sps", v.show_hypothesis);
      read(l, "descriptors", v.show_descriptors);
      read(l, "sampling_lines", v.show_sampling_lines);
      read(l, "retrieval", v.show_retrieval);
      read(l, "map_index", v.map_index);
      read(l, "map_blurred", v.map_blurred);
      if (l.contains("map")) {
        const auto m = map_layer_from_name(l.at("map").get<std::string>());
        if (!m) throw std::runtime_error(what + ": field 'layers.map' names no map layer");
        v.map_layer = *m;
      }
    }
    if (doc.contains("inspect") && !doc.at("inspect").is_null()) {
      v.inspect = landmark_from_name(doc.at("inspect").get<std::string>());
      if (!v.inspect) throw std::runtime_error(what + ": field 'inspect' is not fp:K or nfp:K");
    }
    if (doc.contains("review")) {
      const json& r = doc.at("review");
      read(r, "table", v.show_review);
      read(r, "threshold", v.review_threshold);
      int metric = static_cast<int>(v.review_metric);
      read(r, "metric", metric);
      if (metric < 0 || metric >= kReviewMetrics)
        throw std::runtime_error(what + ": field 'review.metric' is not 0 to " +
                                 std::to_string(kReviewMetrics - 1));
      v.review_metric = static_cast<ReviewMetric>(metric);
    }
    if (doc.contains("opacity")) {
      const json& o = doc.at("opacity");
      read(o, "image", v.image_opacity);
      read(o, "mesh", v.mesh_opacity);
      read(o, "shaded", v.shaded_opacity);
      read(o, "map", v.map_opacity);
    }
    read(doc, "marker_size", v.marker_size);
    if (doc.contains("camera")) {
      const json& c = doc.at("camera");
      read(c, "zoom", v.zoom);
      if (c.contains("pan")) {
        const auto pan = c.at("pan").get<std::vector<float>>();
        if (pan.size() != 2) throw std::runtime_error(what + ": field 'camera.pan' is not [x, y]");
        v.pan = {pan[0], pan[1]};
      }
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(what + ": malformed session (" + e.what() + ")");
  }
  if (v.sample_index < 0 || v.move < kMoveFpAll || !(v.zoom > 0) || v.map_index < 0)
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
