#include "shr/common/json_file.h"

#include <Eigen/LU>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>

#include "shr/common/atomic_file.h"
#include "shr/common/input_file.h"
#include "shr/common/limits.h"

namespace shr {

using nlohmann::json;

namespace {

const char* type_name(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "a list";
  return "an object";
}

}  // namespace

JsonValue::JsonValue(const json& value, std::string file, std::string field)
    : value_(&value), file_(std::move(file)), field_(std::move(field)) {}

void JsonValue::fail(const std::string& why) const {
  throw std::runtime_error(field_.empty() ? file_ + ": " + why
                                          : file_ + ": field '" + field_ + "' " + why);
}

std::optional<JsonValue> JsonValue::find(std::string_view key) const {
  if (!value_->is_object()) fail(std::string("is ") + type_name(*value_) + ", not an object");
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  const std::string k(key);
  return JsonValue(*it, file_, field_.empty() ? k : field_ + "." + k);
}

JsonValue JsonValue::at(std::string_view key) const {
  if (auto v = find(key)) return *v;
  const std::string k(key);
  JsonValue(*value_, file_, field_.empty() ? k : field_ + "." + k).fail("is missing");
}

bool JsonValue::has(std::string_view key) const { return find(key).has_value(); }

std::vector<std::string> JsonValue::keys() const {
  if (!value_->is_object()) fail(std::string("is ") + type_name(*value_) + ", not an object");
  std::vector<std::string> out;
  for (const auto& item : value_->items()) out.push_back(item.key());
  return out;
}

std::vector<JsonValue> JsonValue::elements(int count) const {
  if (!value_->is_array()) fail(std::string("is ") + type_name(*value_) + ", not a list");
  if (count >= 0 && value_->size() != static_cast<size_t>(count)) {
    fail("has " + std::to_string(value_->size()) + " elements, not " + std::to_string(count));
  }
  std::vector<JsonValue> out;
  out.reserve(value_->size());
  for (size_t i = 0; i < value_->size(); ++i) {
    out.emplace_back((*value_)[i], file_, field_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<JsonValue> JsonValue::elements_at_most(size_t max) const {
  if (value_->is_array() && value_->size() > max)
    fail("has " + std::to_string(value_->size()) + " elements, more than the " + std::to_string(max) + " read");
  return elements();
}

double JsonValue::number() const {
  if (!value_->is_number()) fail(std::string("is ") + type_name(*value_) + ", not a number");
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("is not a finite number");
  return v;
}

float JsonValue::real() const {
  const double v = number();
  if (std::abs(v) > std::numeric_limits<float>::max()) fail("is out of range");
  return static_cast<float>(v);
}

int JsonValue::integer() const {
  const double v = number();
  if (v != std::floor(v)) fail("is not a whole number");
  // Compared as a double, before the conversion: 4294967296 must not wrap to 0.
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    fail("is out of range (" + value_->dump() + ")");
  return static_cast<int>(v);
}

int JsonValue::integer(int lo, int hi) const {
  const int v = integer();
  if (v < lo || v > hi)
    fail("is " + std::to_string(v) + "; it must be " + std::to_string(lo) + " to " + std::to_string(hi));
  return v;
}

bool JsonValue::boolean() const {
  if (!value_->is_boolean()) fail(std::string("is ") + type_name(*value_) + ", not a boolean");
  return value_->get<bool>();
}

std::string JsonValue::text() const {
  if (!value_->is_string()) fail(std::string("is ") + type_name(*value_) + ", not a string");
  return value_->get<std::string>();
}

template <typename T, typename Fast, typename Checked>
std::vector<T> JsonValue::converted(int count, Fast fast, Checked checked) const {
  if (!value_->is_array() || (count >= 0 && value_->size() != static_cast<size_t>(count))) {
    elements(count);  // fails saying which
  }
  std::vector<T> out;
  out.reserve(value_->size());
  for (size_t i = 0; i < value_->size(); ++i) {
    const json& e = (*value_)[i];
    if (const std::optional<T> v = fast(e)) {
      out.push_back(*v);
    } else {
      out.push_back(checked(JsonValue(e, file_, field_ + "[" + std::to_string(i) + "]")));
    }
  }
  return out;
}

std::vector<float> JsonValue::reals(int count) const {
  return converted<float>(
      count,
      [](const json& e) -> std::optional<float> {
        if (!e.is_number()) return std::nullopt;
        const double v = e.get<double>();
        const bool ok = std::isfinite(v) && std::abs(v) <= std::numeric_limits<float>::max();
        return ok ? std::optional<float>(static_cast<float>(v)) : std::nullopt;
      },
      [](const JsonValue& e) { return e.real(); });
}

std::vector<int> JsonValue::integers(int count) const {
  return converted<int>(
      count,
      [](const json& e) -> std::optional<int> {
        if (!e.is_number_integer()) return std::nullopt;
        const auto v = e.get<int64_t>();
        using limits = std::numeric_limits<int>;
        const bool ok = v >= limits::min() && v <= limits::max();
        return ok ? std::optional<int>(static_cast<int>(v)) : std::nullopt;
      },
      [](const JsonValue& e) { return e.integer(); });
}

std::vector<bool> JsonValue::booleans(int count) const {
  return converted<bool>(
      count,
      [](const json& e) {
        return e.is_boolean() ? std::optional<bool>(e.get<bool>()) : std::nullopt;
      },
      [](const JsonValue& e) { return e.boolean(); });
}

Eigen::VectorXf JsonValue::vector(int count) const {
  const std::vector<float> v = reals(count);
  return Eigen::Map<const Eigen::VectorXf>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Eigen::Matrix2Xf JsonValue::points(int count) const {
  if (!value_->is_array() || (count >= 0 && value_->size() != static_cast<size_t>(count))) {
    fail("must be a list of " + (count >= 0 ? std::to_string(count) + " " : "") +
         "[x, y] points");
  }
  const std::vector<JsonValue> list = elements();
  Eigen::Matrix2Xf p(2, static_cast<Eigen::Index>(list.size()));
  for (size_t i = 0; i < list.size(); ++i) {
    const json& xy = list[i].raw();
    if (!xy.is_array() || xy.size() != 2 || !xy[0].is_number() || !xy[1].is_number()) {
      list[i].fail("is not an [x, y] pair of numbers");
    }
    const std::vector<float> v = list[i].reals();
    if (std::abs(v[0]) > limits::kMaxCoordinate || std::abs(v[1]) > limits::kMaxCoordinate)
      list[i].fail("lies outside +-" + std::to_string(static_cast<int>(limits::kMaxCoordinate)) + " pixels");
    p.col(static_cast<Eigen::Index>(i)) << v[0], v[1];
  }
  return p;
}

Eigen::MatrixXf JsonValue::matrix(int rows, int cols) const {
  const std::string shape = "must be a " + std::to_string(rows) + "x" + std::to_string(cols) +
                            " matrix (a list of rows)";
  if (!value_->is_array() || value_->size() != static_cast<size_t>(rows)) fail(shape);
  Eigen::MatrixXf m(rows, cols);
  const std::vector<JsonValue> list = elements();
  for (int r = 0; r < rows; ++r) {
    const json& row = list[static_cast<size_t>(r)].raw();
    if (!row.is_array() || row.size() != static_cast<size_t>(cols)) fail(shape);
    const std::vector<float> v = list[static_cast<size_t>(r)].reals();
    for (int c = 0; c < cols; ++c) m(r, c) = v[static_cast<size_t>(c)];
  }
  return m;
}

std::string rotation_problem(const Eigen::Matrix3f& r) {
  const float err = (r * r.transpose() - Eigen::Matrix3f::Identity()).norm();
  if (!(err <= 1e-3f))
    return "is not a rotation (R R^T differs from I by " + std::to_string(err) + ")";
  if (!(r.determinant() > 0)) return "is a reflection (determinant -1), not a rotation";
  return {};
}

Eigen::Matrix3f JsonValue::rotation() const {
  const Eigen::Matrix3f r = matrix(3, 3);
  if (const std::string problem = rotation_problem(r); !problem.empty()) fail(problem);
  return r;
}

float JsonValue::real_or(std::string_view key, float fallback) const {
  const auto v = find(key);
  return v ? v->real() : fallback;
}

int JsonValue::integer_or(std::string_view key, int fallback) const {
  const auto v = find(key);
  return v ? v->integer() : fallback;
}

bool JsonValue::boolean_or(std::string_view key, bool fallback) const {
  const auto v = find(key);
  return v ? v->boolean() : fallback;
}

std::string JsonValue::text_or(std::string_view key, const std::string& fallback) const {
  const auto v = find(key);
  return v ? v->text() : fallback;
}

JsonDocument::JsonDocument(json doc, std::string file)
    : doc_(std::move(doc)), file_(std::move(file)) {}

JsonDocument parse_json(const std::string& text, const std::string& file) {
  // nlohmann keeps the last of a key given twice, silently: a second "imagePath" would send
  // one image's points to another.
  std::vector<std::set<std::string>> keys;  // of each object being read, innermost last
  const auto refuse_duplicate_keys = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) keys.emplace_back();
    if (event == json::parse_event_t::object_end) keys.pop_back();
    if (event == json::parse_event_t::key && !keys.back().insert(parsed.get<std::string>()).second)
      throw std::runtime_error(file + ": the key '" + parsed.get<std::string>() + "' is given twice in one object");
    return true;
  };
  try {
    return JsonDocument(json::parse(text, refuse_duplicate_keys), file);
  } catch (const json::exception& e) {
    throw std::runtime_error(file + ": not valid JSON (" + e.what() + ")");
  }
}

JsonDocument read_json_file(const std::string& file, const std::string& what) {
  const std::optional<std::string> text = read_input_file(file, limits::kMaxJsonFileBytes, "a JSON file");
  if (!text) throw std::runtime_error(file + ": cannot open " + what);
  return parse_json(*text, file);
}

void write_json_file(const std::string& file, const json& doc, int indent) {
  write_file_atomically(file, [&](std::ostream& out) { out << doc.dump(indent) << '\n'; });
}

int check_format(const JsonValue& root, std::string_view format, int newest) {
  const JsonValue found = root.at("format");
  if (found.text() != format) {
    found.fail("is not \"" + std::string(format) + "\" (it is \"" + found.text() + "\")");
  }
  const JsonValue version = root.at("version");
  const int v = version.integer();
  if (v < 1 || v > newest) {
    version.fail("is " + std::to_string(v) + "; this build reads versions 1 to " +
                 std::to_string(newest));
  }
  return v;
}

}  // namespace shr
