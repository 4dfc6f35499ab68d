#include "shr/model/landmark_sidecar.h"

#include <filesystem>

#include "shr/common/json_file.h"
#include "shr/model/landmark_layout.h"

namespace shr {

namespace {

std::vector<int> read_ids(const JsonValue& doc, std::string_view field, bool required) {
  const auto list = required ? doc.at(field) : doc.find(field);
  if (!list) return {};
  std::vector<int> ids;
  for (const JsonValue& v : list->elements()) {
    ids.push_back(v.integer());
    if (ids.back() < 0) v.fail("is negative, not a vertex id");
  }
  return ids;
}

float read_units(const JsonValue& doc) {
  const auto units = doc.find("units");
  if (!units) return 1.0f;
  const std::string u = units->text();
  if (u == "mm") return 1.0f;
  if (u == "cm") return 10.0f;
  if (u == "m") return 1000.0f;
  units->fail("must be \"mm\", \"cm\" or \"m\", not \"" + u + "\"");
}

}  // namespace

LandmarkSidecar read_landmark_sidecar(const std::string& path) {
  const JsonDocument doc = read_json_file(path, "the landmark file");
  const JsonValue root = doc.root();
  LandmarkSidecar sidecar;
  sidecar.ibug68 = read_ids(root, "ibug68", true);
  if (sidecar.ibug68.size() != kNumIbug) {
    root.at("ibug68").fail("has " + std::to_string(sidecar.ibug68.size()) +
                           " entries, expected 68");
  }
  sidecar.jaw_right = read_ids(root, "jaw_right_extended", false);
  sidecar.jaw_left = read_ids(root, "jaw_left_extended", false);
  sidecar.units_to_mm = read_units(root);
  return sidecar;
}

std::string find_landmark_sidecar(const std::string& model_path) {
  namespace fs = std::filesystem;
  const fs::path model(model_path);
  for (const fs::path& candidate : {fs::path(model).replace_extension(".landmarks.json"),
                                    model.parent_path() / "landmarks.json"}) {
    if (fs::is_regular_file(candidate)) return candidate.string();
  }
  return {};
}

}  // namespace shr
