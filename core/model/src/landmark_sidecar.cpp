#include "shr/model/landmark_sidecar.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "shr/model/landmark_layout.h"

namespace shr {

namespace {

std::vector<int> read_ids(const nlohmann::json& doc, const char* field, const std::string& path,
                          bool required) {
  if (!doc.contains(field)) {
    if (required) throw std::runtime_error(path + ": missing field '" + field + "'");
    return {};
  }
  const auto& value = doc.at(field);
  if (!value.is_array()) throw std::runtime_error(path + ": field '" + field + "' is not a list");
  std::vector<int> ids;
  for (const auto& v : value) {
    if (!v.is_number_integer() || v.get<long long>() < 0) {
      throw std::runtime_error(path + ": field '" + field +
                               "' holds something other than a vertex id (" + v.dump() + ")");
    }
    ids.push_back(v.get<int>());
  }
  return ids;
}

float read_units(const nlohmann::json& doc, const std::string& path) {
  if (!doc.contains("units")) return 1.0f;
  const auto& u = doc.at("units");
  if (u == "mm") return 1.0f;
  if (u == "cm") return 10.0f;
  if (u == "m") return 1000.0f;
  throw std::runtime_error(path + ": field 'units' must be \"mm\", \"cm\" or \"m\", not " +
                           u.dump());
}

}  // namespace

LandmarkSidecar read_landmark_sidecar(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the landmark file");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON (" + e.what() + ")");
  }
  if (!doc.is_object()) throw std::runtime_error(path + ": expected a JSON object");
  LandmarkSidecar sidecar;
  sidecar.ibug68 = read_ids(doc, "ibug68", path, true);
  if (sidecar.ibug68.size() != kNumIbug) {
    throw std::runtime_error(path + ": field 'ibug68' has " +
                             std::to_string(sidecar.ibug68.size()) + " entries, expected 68");
  }
  sidecar.jaw_right = read_ids(doc, "jaw_right_extended", path, false);
  sidecar.jaw_left = read_ids(doc, "jaw_left_extended", path, false);
  sidecar.units_to_mm = read_units(doc, path);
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
