// SHR Studio's JSON files: reading them with every error naming the file and the field,
//   "/data/policy.json: field 'networks[2].layers[0].weight' is not a list of numbers",
// and writing them. Private to the project's readers and writers (it exposes nlohmann::json):
// target shr_json.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shr {

// Why `r` is no rotation: "is not a rotation (R R^T differs from I by E)" (orthonormal within
// 1e-3) or "is a reflection (determinant -1), not a rotation"; empty for a rotation. For
// rotations read from files and for those given otherwise (the Python module's).
std::string rotation_problem(const Eigen::Matrix3f& r);

// One value of a document and where it is: the file and the field's path ("a.b[3]").
class JsonValue {
 public:
  JsonValue(const nlohmann::json& value, std::string file, std::string field = {});

  // The member `key` of this object; fails when this is no object or `key` is missing.
  JsonValue at(std::string_view key) const;
  // The member `key`, or nullopt when it is absent (fails when this is no object).
  std::optional<JsonValue> find(std::string_view key) const;
  bool has(std::string_view key) const;
  // The names of this object's members, sorted (fails when this is no object).
  std::vector<std::string> keys() const;
  // The elements of this list; fails when this is no list, or (count >= 0) a list of
  // another length.
  std::vector<JsonValue> elements(int count = -1) const;
  // The elements of a list of at most `max` (a reader's cap, limits.h).
  std::vector<JsonValue> elements_at_most(size_t max) const;

  // Typed values; each fails naming the field when the value has another type.
  double number() const;  // finite
  float real() const;     // finite, within float's range
  int integer() const;    // a whole number within int's range
  int integer(int lo, int hi) const;  // a whole number in [lo, hi] (a reader's cap, limits.h)
  bool boolean() const;
  std::string text() const;
  // A list of finite numbers (count >= 0: of that length).
  std::vector<float> reals(int count = -1) const;
  std::vector<int> integers(int count = -1) const;
  std::vector<bool> booleans(int count = -1) const;
  // Lists of exactly N, as arrays.
  template <size_t N>
  std::array<float, N> reals() const { return as_array<N>(reals(static_cast<int>(N))); }
  template <size_t N>
  std::array<bool, N> booleans() const { return as_array<N>(booleans(static_cast<int>(N))); }
  // The Eigen forms of the files' geometry: a list of finite floats; a list of [x, y] pairs
  // (image pixels, within +-limits::kMaxCoordinate) as the columns of a 2xN matrix; a
  // rows x cols matrix written as a list of rows.
  Eigen::VectorXf vector(int count = -1) const;
  Eigen::Matrix2Xf points(int count = -1) const;
  Eigen::MatrixXf matrix(int rows, int cols) const;
  // A 3x3 rotation: rotation_problem's rule.
  Eigen::Matrix3f rotation() const;
  // A member with a default when absent.
  float real_or(std::string_view key, float fallback) const;
  int integer_or(std::string_view key, int fallback) const;
  bool boolean_or(std::string_view key, bool fallback) const;
  std::string text_or(std::string_view key, const std::string& fallback) const;

  // Throws std::runtime_error "FILE: field 'FIELD' WHY" (the document: "FILE: WHY").
  [[noreturn]] void fail(const std::string& why) const;

  const nlohmann::json& raw() const { return *value_; }
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  // The elements of this list (count >= 0: of that length), each by `fast` where it is
  // well-formed, else by its checked accessor `checked`, which names it and fails: a list
  // of thousands of features makes no field paths while it reads well.
  template <typename T, typename Fast, typename Checked>
  std::vector<T> converted(int count, Fast fast, Checked checked) const;
  template <size_t N, typename T>
  static std::array<T, N> as_array(const std::vector<T>& v) {
    std::array<T, N> out{};
    std::copy(v.begin(), v.end(), out.begin());
    return out;
  }

  const nlohmann::json* value_;
  std::string file_, field_;
};

// A parsed document that owns its JSON.
class JsonDocument {
 public:
  JsonDocument(nlohmann::json doc, std::string file);
  JsonValue root() const { return JsonValue(doc_, file_); }
  const std::string& file() const { return file_; }

 private:
  nlohmann::json doc_;
  std::string file_;
};

// Parses `text` (from `file`, for messages); throws naming the file when it is no JSON, and
// naming the key when an object gives one twice.
JsonDocument parse_json(const std::string& text, const std::string& file);
// Reads and parses `file`; `what` names the kind of file in the error when it cannot be
// opened ("FILE: cannot open WHAT").
JsonDocument read_json_file(const std::string& file, const std::string& what);

// Writes `doc` and a newline to `file` atomically (atomic_file.h), indented by `indent` spaces
// (-1: on one line); throws std::runtime_error "FILE: cannot write ..." when that fails.
void write_json_file(const std::string& file, const nlohmann::json& doc, int indent = -1);

// Checks the document's "format" is `format` and its integer "version" lies in
// [1, newest]; returns the version.
int check_format(const JsonValue& root, std::string_view format, int newest);

}  // namespace shr
