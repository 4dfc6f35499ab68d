#include "shr/data/cvat_xml.h"

#include <expat.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "shr/common/excerpt.h"
#include "shr/common/limits.h"

namespace shr {

namespace {

constexpr const char* kVersion = "1.1";

// Text as an XML attribute value.
std::string escaped(const std::string& text, const std::string& image) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\t': out += "&#9;"; break;
      case '\n': out += "&#10;"; break;
      case '\r': out += "&#13;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          throw std::invalid_argument(image + ": its name holds a control character, which XML cannot hold");
        out += c;
    }
  }
  return out;
}

std::string coordinates(const Eigen::Vector2f& ours) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3f,%.3f", tool_coordinate(ours.x()), tool_coordinate(ours.y()));
  return text;
}

// The reader's state between expat's callbacks. Expat is C: an exception must not cross it, so
// a problem is kept and the parser stopped; parse_cvat_xml throws it after.
struct Reader {
  XML_Parser parser = nullptr;
  std::string file;
  std::vector<std::string> open;  // the elements open, outermost first
  std::string version;
  bool has_version = false;
  std::vector<ImageAnnotation> images;
  std::set<std::string> names;
  std::string problem;

  std::string line() const { return "line " + std::to_string(XML_GetCurrentLineNumber(parser)); }
  void fail(const std::string& where, const std::string& why) {
    if (problem.empty()) problem = file + ": " + where + ": " + why;
    XML_StopParser(parser, XML_FALSE);
  }
};

std::map<std::string, std::string> attributes_of(const XML_Char** attributes) {
  std::map<std::string, std::string> out;
  for (int i = 0; attributes[i]; i += 2) out[attributes[i]] = attributes[i + 1];
  return out;
}

// A number of the whole text, or nullopt.
std::optional<double> number(const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || at != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

// The attribute `key` of an element; fails when it is missing.
const std::string* required(Reader& r, const std::map<std::string, std::string>& a,
                            const std::string& key, const std::string& where) {
  const auto found = a.find(key);
  if (found != a.end()) return &found->second;
  r.fail(where, "has no " + key + " attribute");
  return nullptr;
}

void start_image(Reader& r, const std::map<std::string, std::string>& a) {
  const std::string at = "<image> (" + r.line() + ")";
  const std::string* name = required(r, a, "name", at);
  const std::string* width = name ? required(r, a, "width", at) : nullptr;
  const std::string* height = width ? required(r, a, "height", at) : nullptr;
  if (!height) return;
  ImageAnnotation image;
  image.image = std::filesystem::path(*name).filename().string();
  image.where = "<image name=\"" + excerpt(*name) + "\"> (" + r.line() + ")";
  for (const auto& [text, side] : {std::pair{width, &image.size.width}, {height, &image.size.height}}) {
    const std::optional<double> v = number(*text);
    if (!v || *v != std::floor(*v) || *v < 1 || *v > limits::kMaxImageSide)
      return r.fail(image.where, "size '" + excerpt(*text) + "' is not a whole number of pixels in [1, " +
                                     std::to_string(limits::kMaxImageSide) + "]");
    *side = static_cast<int>(*v);
  }
  if (!r.names.insert(image.image).second) return r.fail(image.where, "the image is given twice");
  r.images.push_back(std::move(image));
}

void start_points(Reader& r, const std::map<std::string, std::string>& a) {
  const std::string* label = required(r, a, "label", "<points> (" + r.line() + ")");
  if (!label) return;
  AnnotatedPoint p;
  p.label = *label;
  p.where = "<points label=\"" + excerpt(*label) + "\"> (" + r.line() + ")";
  const std::string* points = required(r, a, "points", p.where);
  if (!points) return;
  const size_t comma = points->find(',');
  if (points->find(';') != std::string::npos)
    return r.fail(p.where, "holds more than one point; a landmark is one point");
  const std::optional<double> x = number(points->substr(0, comma));
  const std::optional<double> y = comma == std::string::npos ? std::nullopt : number(points->substr(comma + 1));
  if (!x || !y || std::abs(*x) > limits::kMaxCoordinate || std::abs(*y) > limits::kMaxCoordinate)
    return r.fail(p.where, "points '" + excerpt(*points) + "' is not one point x,y within +-1000000 pixels");
  p.at = {our_coordinate(*x), our_coordinate(*y)};
  if (const auto occluded = a.find("occluded"); occluded != a.end()) {
    if (occluded->second != "0" && occluded->second != "1")
      return r.fail(p.where, "occluded '" + excerpt(occluded->second) + "' is not 0 or 1");
    p.occluded = occluded->second == "1";
  }
  r.images.back().points.push_back(std::move(p));
}

// What may open inside the innermost open element; fails on anything else.
void start_element(void* data, const XML_Char* name, const XML_Char** attributes) {
  Reader& r = *static_cast<Reader*>(data);
  const std::string element = name;
  const std::string parent = r.open.empty() ? "" : r.open.back();
  const std::string where = "<" + excerpt(element) + "> (" + r.line() + ")";
  r.open.push_back(element);
  if (!r.problem.empty()) return;  // expat may call on after a stop
  if (parent.empty()) {
    if (element != "annotations") r.fail(where, "the document is not CVAT XML (its root is not <annotations>)");
  } else if (std::find(r.open.begin(), r.open.end(), "meta") != r.open.end()) {
    return;  // <meta> holds what it likes, an <image> of its own too: none is a shape's
  } else if (parent == "annotations") {
    if (element == "image") return start_image(r, attributes_of(attributes));
    if (element == "track")
      return r.fail(where, "is CVAT for video; export the task as CVAT for images 1.1");
    if (element != "version" && element != "meta")
      r.fail(where, "is not an element of CVAT for images 1.1");
  } else if (parent == "image") {
    if (element != "points") r.fail(where, "is no landmark: only <points> shapes are read");
    else start_points(r, attributes_of(attributes));
  } else if (parent == "points") {
    if (element != "attribute") r.fail(where, "is not an element of a <points> shape");
  } else {
    r.fail(where, "is not an element of CVAT for images 1.1");
  }
}

void end_element(void* data, const XML_Char* name) {
  Reader& r = *static_cast<Reader*>(data);
  if (!r.open.empty()) r.open.pop_back();
  if (!r.problem.empty() || std::string(name) != "version" || r.open.size() != 1) return;
  r.has_version = true;
  if (r.version != kVersion)
    r.fail("<version> (" + r.line() + ")", "is '" + excerpt(r.version) + "', not " + kVersion);
}

void text(void* data, const XML_Char* s, int length) {
  Reader& r = *static_cast<Reader*>(data);
  if (!r.open.empty() && r.open.back() == "version") r.version.append(s, static_cast<size_t>(length));
}

// Entities declared in a DOCTYPE are how an XML file grows a billion-fold ("billion laughs")
// or reads other files; CVAT never writes one, so the first declaration ends the read.
void entity_declaration(void* data, const XML_Char* name, int, const XML_Char*, int,
                        const XML_Char*, const XML_Char*, const XML_Char*, const XML_Char*) {
  Reader& r = *static_cast<Reader*>(data);
  r.fail("line " + std::to_string(XML_GetCurrentLineNumber(r.parser)),
         "declares the entity '" + excerpt(name) + "'; CVAT XML declares none");
}

}  // namespace

std::string cvat_xml(const std::vector<ImageAnnotation>& images) {
  std::string xml = "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<annotations>\n  <version>" +
                    std::string(kVersion) + "</version>\n  <meta>\n    <task>\n      <size>" +
                    std::to_string(images.size()) +
                    "</size>\n      <mode>annotation</mode>\n      <labels>\n";
  for (const std::string& label : annotation_labels())
    xml += "        <label>\n          <name>" + label + "</name>\n          <type>points</type>\n"
           "          <attributes>\n          </attributes>\n        </label>\n";
  xml += "      </labels>\n    </task>\n  </meta>\n";
  for (size_t i = 0; i < images.size(); ++i) {
    const ImageAnnotation& a = images[i];
    xml += "  <image id=\"" + std::to_string(i) + "\" name=\"" + escaped(a.image, a.image) +
           "\" width=\"" + std::to_string(a.size.width) + "\" height=\"" +
           std::to_string(a.size.height) + "\">\n";
    for (const AnnotatedPoint& p : a.points)
      xml += "    <points label=\"" + escaped(p.label, a.image) + "\" source=\"manual\" occluded=\"" +
             (p.occluded ? "1" : "0") + "\" points=\"" + coordinates(p.at) + "\" z_order=\"0\">\n    </points>\n";
    xml += "  </image>\n";
  }
  return xml + "</annotations>\n";
}

std::vector<ImageAnnotation> parse_cvat_xml(const std::string& text_, const std::string& file) {
  const std::unique_ptr<std::remove_pointer_t<XML_Parser>, void (*)(XML_Parser)> parser(
      XML_ParserCreate(nullptr), XML_ParserFree);
  if (!parser) throw std::runtime_error(file + ": cannot start the XML parser");
  Reader r;
  r.parser = parser.get();
  r.file = file;
  XML_SetUserData(r.parser, &r);
  XML_SetElementHandler(r.parser, start_element, end_element);
  XML_SetCharacterDataHandler(r.parser, text);
  XML_SetEntityDeclHandler(r.parser, entity_declaration);
  // One call: the size is capped (limits.h), and expat takes an int length.
  const XML_Status status = XML_Parse(r.parser, text_.data(), static_cast<int>(text_.size()), XML_TRUE);
  if (!r.problem.empty()) throw std::runtime_error(r.problem);
  if (status != XML_STATUS_OK) {
    throw std::runtime_error(file + ": line " + std::to_string(XML_GetCurrentLineNumber(r.parser)) +
                             ": not well-formed XML (" + XML_ErrorString(XML_GetErrorCode(r.parser)) + ")");
  }
  if (!r.has_version) throw std::runtime_error(file + ": <annotations> has no <version>");
  for (const ImageAnnotation& a : r.images) check_annotation(a, file);
  return r.images;
}

std::vector<ImageAnnotation> read_cvat_xml(const std::string& path) {
  return parse_cvat_xml(read_annotation_file(path), path);
}

}  // namespace shr
