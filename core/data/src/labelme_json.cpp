#include "shr/data/labelme_json.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "shr/common/excerpt.h"
#include "shr/common/json_file.h"
#include "shr/common/limits.h"
#include "shr/common/nul_free.h"

namespace shr {

namespace {

using json = nlohmann::json;

// At most one shape per landmark is read, and a few more to say what is extra.
constexpr size_t kMaxShapes = 1000;

std::string field_name(const JsonValue& v) { return "field '" + v.field() + "'"; }

// A name the file gives (imagePath, a label): one with a NUL byte would be cut where it is
// printed or opened.
std::string name_at(const JsonValue& v) {
  const std::string name = v.text();
  if (const std::string problem = nul_problem(name); !problem.empty()) v.fail(problem);
  return name;
}

AnnotatedPoint shape_point(const JsonValue& shape) {
  if (const std::string type = shape.at("shape_type").text(); type != "point")
    shape.at("shape_type").fail("is '" + type + "'; only point shapes are landmarks");
  AnnotatedPoint p;
  p.label = name_at(shape.at("label"));
  p.where = field_name(shape);
  const JsonValue points = shape.at("points");
  const std::vector<JsonValue> pair = points.elements(1)[0].elements(2);
  const double x = pair[0].number(), y = pair[1].number();
  if (std::abs(x) > limits::kMaxCoordinate || std::abs(y) > limits::kMaxCoordinate)
    points.fail("lies outside +-1000000 pixels");
  p.at = {our_coordinate(x), our_coordinate(y)};
  if (const auto flags = shape.find("flags"); flags && !flags->raw().is_null())
    p.occluded = flags->boolean_or("occluded", false);
  return p;
}

}  // namespace

std::string labelme_json(const ImageAnnotation& a, const std::string& image_path) {
  json shapes = json::array();
  for (const AnnotatedPoint& p : a.points) {
    shapes.push_back({{"label", p.label},
                      {"points", {{tool_coordinate(p.at.x()), tool_coordinate(p.at.y())}}},
                      {"group_id", nullptr},
                      {"description", ""},
                      {"shape_type", "point"},
                      {"flags", {{"occluded", p.occluded}}}});
  }
  const json doc = {{"version", kLabelmeVersion}, {"flags", json::object()},
                    {"shapes", shapes},           {"imagePath", image_path},
                    {"imageData", nullptr},       {"imageHeight", a.size.height},
                    {"imageWidth", a.size.width}};
  return doc.dump(2) + "\n";
}

ImageAnnotation parse_labelme_json(const std::string& text, const std::string& file) {
  const JsonDocument doc = parse_json(text, file);
  const JsonValue root = doc.root();
  root.at("version").text();
  ImageAnnotation a;
  const std::string image_path = name_at(root.at("imagePath"));
  a.image = std::filesystem::path(image_path).filename().string();
  a.size = {root.at("imageWidth").integer(1, limits::kMaxImageSide),
            root.at("imageHeight").integer(1, limits::kMaxImageSide)};
  a.where = "imagePath '" + excerpt(image_path) + "'";
  for (const JsonValue& shape : root.at("shapes").elements_at_most(kMaxShapes))
    a.points.push_back(shape_point(shape));
  check_annotation(a, file);
  return a;
}

ImageAnnotation read_labelme_json(const std::string& path) {
  return parse_labelme_json(read_annotation_file(path), path);
}

}  // namespace shr
