#include "shr/data/sample_io.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "shr/common/excerpt.h"
#include "shr/common/input_file.h"
#include "shr/common/json_file.h"
#include "shr/common/limits.h"
#include "shr/common/tool_provenance.h"
#include "shr/data/corrections.h"
#include "shr/data/ibug_pts.h"
#include "shr/data/image_file.h"
#include "shr/data/npy.h"

namespace shr {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "shr-sample";

// ---- writing -------------------------------------------------------------------------

json points_json(const Eigen::Matrix2Xf& p) {
  json a = json::array();
  for (Eigen::Index i = 0; i < p.cols(); ++i) a.push_back({p(0, i), p(1, i)});
  return a;
}

json vector_json(const Eigen::VectorXf& v) {
  return std::vector<float>(v.data(), v.data() + v.size());
}

template <int N>
json visibility_json(const Visibility<N>& v) {
  return {{"self_occluded", v.self_occluded}, {"externally_occluded", v.externally_occluded}};
}

json pose_json(const PoseTruth& p) {
  const Eigen::Matrix<float, 2, 4> m = p.camera.matrix();
  json rotation = json::array();
  for (int r = 0; r < 3; ++r)
    rotation.push_back({p.camera.rotation(r, 0), p.camera.rotation(r, 1), p.camera.rotation(r, 2)});
  return {{"yaw", p.yaw},
          {"pitch", p.pitch},
          {"roll", p.roll},
          {"scale", p.camera.scale},
          {"rotation", rotation},
          {"translation", {p.camera.translation.x(), p.camera.translation.y()}},
          {"matrix", {{m(0, 0), m(0, 1), m(0, 2), m(0, 3)}, {m(1, 0), m(1, 1), m(1, 2), m(1, 3)}}}};
}

json truth_json(const GroundTruth& t) {
  json j = {{"fp", points_json(t.fps)}, {"nfp", points_json(t.nfps)}, {"model", t.model}};
  if (t.pose) j["pose"] = pose_json(*t.pose);
  if (t.identity.size()) j["identity"] = vector_json(t.identity);
  if (t.expression.size()) j["expression"] = vector_json(t.expression);
  if (t.fp_visibility) j["fp_visibility"] = visibility_json(*t.fp_visibility);
  if (t.nfp_visibility) j["nfp_visibility"] = visibility_json(*t.nfp_visibility);
  json occluders = json::array();
  for (const Occluder& o : t.occluders) {
    occluders.push_back({{"x", o.rect.x},
                         {"y", o.rect.y},
                         {"width", o.rect.width},
                         {"height", o.rect.height},
                         {"texture", o.texture}});
  }
  j["occluders"] = occluders;
  return j;
}

void write_maps(const ConfidenceMaps& maps, const fs::path& path) {
  NpyArray a;
  const cv::Size size = maps.size();
  a.shape = {static_cast<size_t>(maps.count()), static_cast<size_t>(size.height),
             static_cast<size_t>(size.width)};
  a.data.reserve(a.shape[0] * a.shape[1] * a.shape[2]);
  for (const cv::Mat& m : maps.maps) {
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    a.data.insert(a.data.end(), c.ptr<float>(), c.ptr<float>() + c.total());
  }
  write_npy(path.string(), a);
}

json transform_json(const Eigen::Matrix<float, 2, 3>& a) {
  return {{a(0, 0), a(0, 1), a(0, 2)}, {a(1, 0), a(1, 1), a(1, 2)}};
}

// ---- reading -------------------------------------------------------------------------

template <int N>
std::optional<Visibility<N>> read_visibility(const JsonValue& truth, std::string_view key) {
  const auto v = truth.find(key);
  if (!v) return std::nullopt;
  return Visibility<N>{v->at("self_occluded").booleans<N>(),
                       v->at("externally_occluded").booleans<N>()};
}

Eigen::VectorXf optional_vector(const JsonValue& parent, std::string_view key) {
  const auto v = parent.find(key);
  return v ? v->vector() : Eigen::VectorXf();
}

// The file an entry names, inside its dataset folder: a dataset from elsewhere must not make a
// reader open (or a later correction write) /etc/... or ../../ (kAllowOutsidePaths opts out).
fs::path file_in_dataset(const JsonValue& file, const fs::path& dir) {
  const fs::path name = file.text();
  const bool outside = name.is_absolute() ||
                       std::any_of(name.begin(), name.end(), [](const fs::path& p) { return p == ".."; });
  const char* allow = std::getenv(kAllowOutsidePaths);
  if (outside && !(allow && std::string(allow) == "1"))
    file.fail("names " + name.string() + ", outside the dataset folder (set " + kAllowOutsidePaths +
              "=1 to allow it)");
  return dir / name;
}

ConfidenceMaps read_maps(const JsonValue& m, int count, const fs::path& dir) {
  const JsonValue file = m.at("file");
  const fs::path npy_path = file_in_dataset(file, dir);
  NpyArray a;
  try {
    a = read_npy(npy_path.string());
  } catch (const std::runtime_error& e) {
    file.fail(std::string("cannot be read: ") + e.what());
  }
  if (a.shape.size() != 3 || static_cast<int>(a.shape[0]) != count) {
    std::string shape;
    for (size_t d : a.shape) shape += (shape.empty() ? "" : ", ") + std::to_string(d);
    file.fail("holds an array of shape [" + shape + "], expected [" + std::to_string(count) +
              ", H, W]");
  }
  // Views of the array, validated before each map gets its own buffer.
  ConfidenceMaps maps;
  const int h = static_cast<int>(a.shape[1]), w = static_cast<int>(a.shape[2]);
  for (int k = 0; k < count; ++k)
    maps.maps.emplace_back(h, w, CV_32F, a.data.data() + static_cast<size_t>(k) * h * w);
  maps.map_to_image = m.at("map_to_image").matrix(2, 3);
  try {
    maps.validate(npy_path.string(), count);
  } catch (const std::invalid_argument& e) {
    m.fail(e.what());
  }
  for (cv::Mat& map : maps.maps) map = map.clone();
  return maps;
}

// {x, y, width, height} in image pixels, within +-limits::kMaxCoordinate: the ROI and the
// occluders reach int pixel arithmetic (crops, fills).
cv::Rect2f read_rect(const JsonValue& o) {
  const cv::Rect2f r(o.at("x").real(), o.at("y").real(), o.at("width").real(), o.at("height").real());
  for (const float v : {r.x, r.y, r.width, r.height})
    if (std::abs(v) > limits::kMaxCoordinate)
      o.fail("lies outside +-" + std::to_string(static_cast<int>(limits::kMaxCoordinate)) + " pixels");
  return r;
}

std::vector<Occluder> read_occluders(const JsonValue& truth) {
  std::vector<Occluder> out;
  const auto list = truth.find("occluders");
  if (!list) return out;
  for (const JsonValue& o : list->elements()) {
    const cv::Rect2f rect = read_rect(o);
    if (!(rect.width >= 0 && rect.height >= 0)) o.fail("has a negative size");
    out.push_back({rect, o.text_or("texture", "")});
  }
  return out;
}

PoseTruth read_pose(const JsonValue& pose) {
  PoseTruth p;
  p.yaw = pose.at("yaw").real();
  p.pitch = pose.at("pitch").real();
  p.roll = pose.at("roll").real();
  p.camera.scale = pose.at("scale").real();
  p.camera.rotation = pose.at("rotation").rotation();
  p.camera.translation = pose.at("translation").vector(2);
  return p;
}

GroundTruth read_truth(const JsonValue& truth) {
  GroundTruth t;
  t.fps = truth.at("fp").points(kNumFPs);
  t.nfps = truth.at("nfp").points(kNumNFPs);
  if (const auto pose = truth.find("pose")) t.pose = read_pose(*pose);
  t.identity = optional_vector(truth, "identity");
  t.expression = optional_vector(truth, "expression");
  t.fp_visibility = read_visibility<kNumFPs>(truth, "fp_visibility");
  t.nfp_visibility = read_visibility<kNumNFPs>(truth, "nfp_visibility");
  t.occluders = read_occluders(truth);
  t.model = truth.text_or("model", "");
  return t;
}

}  // namespace

std::string write_sample(const std::string& dir, const Sample& sample) {
  if (sample.id.empty() || sample.id.find_first_of(std::string("/\0", 2)) != std::string::npos) {
    throw std::invalid_argument("sample id '" + excerpt(sample.id) + "' cannot name a file");
  }
  const fs::path base = fs::path(dir) / sample.id;
  json doc = {{"format", kFormat}, {"version", kSampleFormatVersion}, {"id", sample.id}};
  const std::string image_file = sample.id + ".png";
  const std::string json_path = base.string() + ".json";
  // The JSON is the entry's commit point (dataset_folder.h): gone while its files change.
  fs::remove(json_path);
  write_image_atomically((fs::path(dir) / image_file).string(), sample.image);
  doc["image"] = {
      {"file", image_file}, {"width", sample.image.cols}, {"height", sample.image.rows}};
  doc["roi"] = {{"x", sample.roi.x},
                {"y", sample.roi.y},
                {"width", sample.roi.width},
                {"height", sample.roi.height}};
  const auto add_maps = [&](const std::optional<ConfidenceMaps>& maps, const char* key,
                            const char* suffix) {
    if (!maps) return;
    const std::string file = sample.id + suffix;
    write_maps(*maps, fs::path(dir) / file);
    doc["maps"][key] = {{"file", file}, {"map_to_image", transform_json(maps->map_to_image)}};
  };
  add_maps(sample.fp_maps, "fp", ".fp.npy");
  add_maps(sample.nfp_maps, "nfp", ".nfp.npy");
  if (sample.fp_feature.size()) doc["maps"]["fp_feature"] = vector_json(sample.fp_feature);
  if (sample.truth) doc["truth"] = truth_json(*sample.truth);
  json provenance = sample.provenance.empty() ? json::object() : json::parse(sample.provenance, nullptr, false);
  if (provenance.is_discarded()) provenance = sample.provenance;
  doc["provenance"] = with_tool_provenance(std::move(provenance));
  write_json_file(json_path, doc, 1);
  return json_path;
}

void write_sample_truth(const std::string& json_path, const GroundTruth& truth) {
  const JsonDocument doc = read_json_file(json_path, "the sample");
  check_format(doc.root(), kFormat, kSampleFormatVersion);
  json edited = doc.root().raw();
  edited["truth"] = truth_json(truth);
  write_json_file(json_path, edited, 1);
}

Sample read_sample(const std::string& json_path, ImagePixels pixels) {
  const JsonDocument doc = read_json_file(json_path, "the sample");
  const JsonValue r = doc.root();
  check_format(r, kFormat, kSampleFormatVersion);
  const fs::path dir = fs::path(json_path).parent_path();
  Sample s;
  s.id = r.at("id").text();
  const JsonValue image = r.at("image");
  const fs::path image_path = file_in_dataset(image.at("file"), dir);
  const int width = image.at("width").integer(), height = image.at("height").integer();
  try {
    // Validate checks what register will need: the checks read_rgb_image makes first.
    if (pixels == ImagePixels::Skipped) check_image_size(image_path.string());
    else s.image = read_rgb_image(image_path.string());
  } catch (const std::runtime_error& e) {
    image.at("file").fail(std::string("names ") + e.what());
  }
  if (pixels == ImagePixels::Skipped) {
    if (!fs::is_regular_file(image_path)) image.at("file").fail("names " + image_path.string() + ", which does not exist");
  } else {
    if (s.image.empty())
      image.at("file").fail("names " + image_path.string() + ", which is not a readable image");
    if (width != s.image.cols || height != s.image.rows) {
      image.fail("says " + std::to_string(width) + "x" + std::to_string(height) + ", the file is " +
                 std::to_string(s.image.cols) + "x" + std::to_string(s.image.rows));
    }
  }
  const JsonValue roi = r.at("roi");
  s.roi = read_rect(roi);
  if (!(s.roi.width > 0 && s.roi.height > 0)) roi.fail("must have a positive width and height");
  if (const auto maps = r.find("maps")) {
    if (const auto fp = maps->find("fp")) s.fp_maps = read_maps(*fp, kNumFPs, dir);
    if (const auto nfp = maps->find("nfp")) s.nfp_maps = read_maps(*nfp, kNumNFPs, dir);
    s.fp_feature = optional_vector(*maps, "fp_feature");
  }
  if (const auto truth = r.find("truth")) {
    s.truth = read_truth(*truth);
    try {
      validate(
          *s.truth);  // what the fields' own checks leave (a truth made in Python meets it too)
    } catch (const std::invalid_argument& e) {
      r.fail(e.what());
    }
  }
  if (const auto p = r.find("provenance")) s.provenance = p->raw().dump();
  return s;
}

std::vector<std::string> list_dataset(const std::string& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": not a folder");
  std::vector<std::string> samples, pts;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file() || is_kept_original(entry.path().string())) continue;
    const fs::path& p = entry.path();
    if (p.extension() == ".pts") pts.push_back(p.string());
    if (p.extension() != ".json") continue;
    // Sample documents say so; other JSON documents (dataset.json, notes) are not entries.
    // A file that is not JSON at all, or too large to read, is listed, so that reading it
    // reports the problem.
    json doc = json::value_t::discarded;
    try {
      if (const auto text = read_input_file(p.string(), limits::kMaxJsonFileBytes, "a JSON file"))
        doc = json::parse(*text, nullptr, false);
    } catch (const std::runtime_error&) {  // not a regular file, or too large: listed
    }
    if (doc.is_discarded() || (doc.is_object() && doc.value("format", "") == kFormat)) {
      samples.push_back(p.string());
    }
  }
  std::vector<std::string>& found = samples.empty() ? pts : samples;
  if (found.empty()) {
    throw std::runtime_error(dir + ": holds no samples (no " + kFormat +
                             " .json documents, no .pts files)");
  }
  std::sort(found.begin(), found.end());
  return found;
}

Sample read_dataset_entry(const std::string& path, ImagePixels pixels) {
  return fs::path(path).extension() == ".pts" ? read_pts_sample(path) : read_sample(path, pixels);
}

std::string entry_id(const std::string& path) {
  if (fs::path(path).extension() == ".pts") return fs::path(path).stem().string();
  const JsonDocument doc = read_json_file(path, "the sample");
  check_format(doc.root(), kFormat, kSampleFormatVersion);
  return doc.root().at("id").text();
}

std::string entry_image(const std::string& path) {
  if (fs::path(path).extension() == ".pts") return pts_image(path);
  const JsonDocument doc = read_json_file(path, "the sample");
  check_format(doc.root(), kFormat, kSampleFormatVersion);
  return file_in_dataset(doc.root().at("image").at("file"), fs::path(path).parent_path()).string();
}

}  // namespace shr
