#include "shr/data/sample_io.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "shr/data/ibug_pts.h"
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

// Reading a document with every error naming the file and the field.
class Reader {
 public:
  Reader(const json& doc, std::string path) : doc_(doc), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw std::runtime_error(path_ + ": field '" + field + "' " + why);
  }

  // The value at a dotted path ("truth.pose.yaw"); nullptr when absent and optional.
  const json* find(const std::string& field, bool required = true) const {
    const json* node = &doc_;
    size_t start = 0;
    while (start <= field.size()) {
      const size_t dot = field.find('.', start);
      const std::string key = field.substr(start, dot - start);
      if (!node->is_object() || !node->contains(key)) {
        if (required) fail(field, "is missing");
        return nullptr;
      }
      node = &(*node)[key];
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    return node;
  }

  float number(const std::string& field) const {
    const json& v = *find(field);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(field, "is not a finite number");
    return v.get<float>();
  }

  std::string text(const std::string& field) const {
    const json& v = *find(field);
    if (!v.is_string()) fail(field, "is not a string");
    return v.get<std::string>();
  }

  Eigen::Matrix2Xf points(const std::string& field, int count) const {
    const json& v = *find(field);
    if (!v.is_array() || static_cast<int>(v.size()) != count) {
      fail(field, "must be a list of " + std::to_string(count) + " [x, y] points");
    }
    Eigen::Matrix2Xf p(2, count);
    for (int i = 0; i < count; ++i) {
      const json& xy = v[i];
      if (!xy.is_array() || xy.size() != 2 || !xy[0].is_number() || !xy[1].is_number()) {
        fail(field + "[" + std::to_string(i) + "]", "is not an [x, y] pair of numbers");
      }
      p(0, i) = xy[0].get<float>();
      p(1, i) = xy[1].get<float>();
      if (!p.col(i).allFinite()) fail(field + "[" + std::to_string(i) + "]", "is not finite");
    }
    return p;
  }

  Eigen::VectorXf vector(const std::string& field) const {
    const json* v = find(field, false);
    if (!v) return {};
    if (!v->is_array()) fail(field, "is not a list of numbers");
    Eigen::VectorXf out(static_cast<Eigen::Index>(v->size()));
    for (size_t i = 0; i < v->size(); ++i) {
      if (!(*v)[i].is_number()) fail(field, "is not a list of numbers");
      out[static_cast<Eigen::Index>(i)] = (*v)[i].get<float>();
    }
    if (!out.allFinite()) fail(field, "holds NaN or Inf");
    return out;
  }

  template <int N>
  std::array<bool, N> flags(const std::string& field) const {
    const json& v = *find(field);
    if (!v.is_array() || v.size() != N)
      fail(field, "must be a list of " + std::to_string(N) + " booleans");
    std::array<bool, N> out{};
    for (int i = 0; i < N; ++i) {
      if (!v[i].is_boolean()) fail(field, "must be a list of " + std::to_string(N) + " booleans");
      out[i] = v[i].get<bool>();
    }
    return out;
  }

  template <int N>
  std::optional<Visibility<N>> visibility(const std::string& field) const {
    if (!find(field, false)) return std::nullopt;
    return Visibility<N>{flags<N>(field + ".self_occluded"),
                         flags<N>(field + ".externally_occluded")};
  }

  template <int R, int C>
  Eigen::Matrix<float, R, C> matrix(const std::string& field) const {
    const json& v = *find(field);
    Eigen::Matrix<float, R, C> m;
    if (!v.is_array() || v.size() != R)
      fail(field, "must be a " + std::to_string(R) + "x" + std::to_string(C) + " matrix");
    for (int r = 0; r < R; ++r) {
      if (!v[r].is_array() || v[r].size() != C)
        fail(field, "must be a " + std::to_string(R) + "x" + std::to_string(C) + " matrix");
      for (int c = 0; c < C; ++c) {
        if (!v[r][c].is_number()) fail(field, "holds something other than a number");
        m(r, c) = v[r][c].get<float>();
      }
    }
    if (!m.allFinite()) fail(field, "holds NaN or Inf");
    return m;
  }

  const std::string& path() const { return path_; }

 private:
  const json& doc_;
  std::string path_;
};

ConfidenceMaps read_maps(const Reader& r, const std::string& field, int count,
                         const fs::path& dir) {
  const std::string file = r.text(field + ".file");
  const fs::path npy_path = dir / file;
  NpyArray a;
  try {
    a = read_npy(npy_path.string());
  } catch (const std::runtime_error& e) {
    r.fail(field + ".file", std::string("cannot be read: ") + e.what());
  }
  if (a.shape.size() != 3 || static_cast<int>(a.shape[0]) != count) {
    std::string shape;
    for (size_t d : a.shape) shape += (shape.empty() ? "" : ", ") + std::to_string(d);
    r.fail(field + ".file", "holds an array of shape [" + shape + "], expected [" +
                                std::to_string(count) + ", H, W]");
  }
  ConfidenceMaps maps;
  const int h = static_cast<int>(a.shape[1]), w = static_cast<int>(a.shape[2]);
  for (int k = 0; k < count; ++k) {
    maps.maps.push_back(
        cv::Mat(h, w, CV_32F, a.data.data() + static_cast<size_t>(k) * h * w).clone());
  }
  maps.map_to_image = r.matrix<2, 3>(field + ".map_to_image");
  try {
    maps.validate(npy_path.string(), count);
  } catch (const std::invalid_argument& e) {
    r.fail(field, e.what());
  }
  return maps;
}

std::vector<Occluder> read_occluders(const Reader& r) {
  std::vector<Occluder> out;
  const json* list = r.find("truth.occluders", false);
  if (!list) return out;
  if (!list->is_array()) r.fail("truth.occluders", "is not a list");
  for (size_t i = 0; i < list->size(); ++i) {
    const std::string field = "truth.occluders[" + std::to_string(i) + "]";
    const json& o = (*list)[i];
    float v[4];
    const char* keys[4] = {"x", "y", "width", "height"};
    for (int k = 0; k < 4; ++k) {
      if (!o.is_object() || !o.contains(keys[k]) || !o[keys[k]].is_number()) {
        r.fail(field + "." + keys[k], "is missing or not a number");
      }
      v[k] = o[keys[k]].get<float>();
    }
    if (!(v[2] >= 0 && v[3] >= 0)) r.fail(field, "has a negative size");
    const std::string texture =
        o.contains("texture") && o["texture"].is_string() ? o["texture"].get<std::string>() : "";
    out.push_back({cv::Rect2f(v[0], v[1], v[2], v[3]), texture});
  }
  return out;
}

PoseTruth read_pose(const Reader& r) {
  PoseTruth p;
  p.yaw = r.number("truth.pose.yaw");
  p.pitch = r.number("truth.pose.pitch");
  p.roll = r.number("truth.pose.roll");
  p.camera.scale = r.number("truth.pose.scale");
  p.camera.rotation = r.matrix<3, 3>("truth.pose.rotation");
  const Eigen::VectorXf t = r.vector("truth.pose.translation");
  if (t.size() != 2) r.fail("truth.pose.translation", "must be [x, y]");
  p.camera.translation = t;
  if (!(p.camera.scale > 0)) r.fail("truth.pose.scale", "must be positive");
  const float err =
      (p.camera.rotation * p.camera.rotation.transpose() - Eigen::Matrix3f::Identity()).norm();
  if (err > 1e-3f)
    r.fail("truth.pose.rotation",
           "is not a rotation (R R^T differs from I by " + std::to_string(err) + ")");
  return p;
}

}  // namespace

std::string write_sample(const std::string& dir, const Sample& sample) {
  if (sample.id.empty() || sample.id.find('/') != std::string::npos) {
    throw std::invalid_argument("sample id '" + sample.id + "' cannot name a file");
  }
  const fs::path base = fs::path(dir) / sample.id;
  json doc = {{"format", kFormat}, {"version", kSampleFormatVersion}, {"id", sample.id}};
  const std::string image_file = sample.id + ".png";
  cv::Mat bgr;
  cv::cvtColor(sample.image, bgr, cv::COLOR_RGB2BGR);
  if (!cv::imwrite((fs::path(dir) / image_file).string(), bgr)) {
    throw std::runtime_error((fs::path(dir) / image_file).string() + ": cannot write the image");
  }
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
  if (!sample.provenance.empty()) {
    const json provenance = json::parse(sample.provenance, nullptr, false);
    doc["provenance"] = provenance.is_discarded() ? json(sample.provenance) : provenance;
  }
  const std::string json_path = base.string() + ".json";
  std::ofstream out(json_path);
  out << doc.dump(1) << '\n';
  if (!out) throw std::runtime_error(json_path + ": cannot write");
  return json_path;
}

Sample read_sample(const std::string& json_path) {
  std::ifstream in(json_path);
  if (!in) throw std::runtime_error(json_path + ": cannot open");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(json_path + ": not valid JSON (" + e.what() + ")");
  }
  const Reader r(doc, json_path);
  if (r.text("format") != kFormat) r.fail("format", "is not \"" + std::string(kFormat) + "\"");
  const json& version = *r.find("version");
  if (!version.is_number_integer() || version.get<int>() < 1 ||
      version.get<int>() > kSampleFormatVersion) {
    r.fail("version", "is " + version.dump() + "; this build reads versions 1 to " +
                          std::to_string(kSampleFormatVersion));
  }
  const fs::path dir = fs::path(json_path).parent_path();
  Sample s;
  s.id = r.text("id");
  const fs::path image_path = dir / r.text("image.file");
  const cv::Mat bgr = cv::imread(image_path.string(), cv::IMREAD_COLOR);
  if (bgr.empty())
    r.fail("image.file", "names " + image_path.string() + ", which is not a readable image");
  cv::cvtColor(bgr, s.image, cv::COLOR_BGR2RGB);
  if (r.number("image.width") != s.image.cols || r.number("image.height") != s.image.rows) {
    r.fail("image", "says " + std::to_string(static_cast<int>(r.number("image.width"))) + "x" +
                        std::to_string(static_cast<int>(r.number("image.height"))) +
                        ", the file is " + std::to_string(s.image.cols) + "x" +
                        std::to_string(s.image.rows));
  }
  s.roi = {r.number("roi.x"), r.number("roi.y"), r.number("roi.width"), r.number("roi.height")};
  if (!(s.roi.width > 0 && s.roi.height > 0))
    r.fail("roi", "must have a positive width and height");
  if (r.find("maps.fp", false)) s.fp_maps = read_maps(r, "maps.fp", kNumFPs, dir);
  if (r.find("maps.nfp", false)) s.nfp_maps = read_maps(r, "maps.nfp", kNumNFPs, dir);
  s.fp_feature = r.vector("maps.fp_feature");
  if (r.find("truth", false)) {
    GroundTruth t;
    t.fps = r.points("truth.fp", kNumFPs);
    t.nfps = r.points("truth.nfp", kNumNFPs);
    if (r.find("truth.pose", false)) t.pose = read_pose(r);
    t.identity = r.vector("truth.identity");
    t.expression = r.vector("truth.expression");
    t.fp_visibility = r.visibility<kNumFPs>("truth.fp_visibility");
    t.nfp_visibility = r.visibility<kNumNFPs>("truth.nfp_visibility");
    t.occluders = read_occluders(r);
    if (const json* model = r.find("truth.model", false); model && model->is_string()) {
      t.model = model->get<std::string>();
    }
    s.truth = std::move(t);
  }
  if (const json* p = r.find("provenance", false)) s.provenance = p->dump();
  return s;
}

std::vector<std::string> list_dataset(const std::string& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": not a folder");
  std::vector<std::string> samples, pts;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const fs::path& p = entry.path();
    if (p.extension() == ".pts") pts.push_back(p.string());
    if (p.extension() != ".json") continue;
    // Sample documents say so; other JSON documents (dataset.json, notes) are not entries.
    // A file that is not JSON at all is listed, so that reading it reports the problem.
    std::ifstream in(p);
    const json doc = json::parse(in, nullptr, false);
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

Sample read_dataset_entry(const std::string& path) {
  return fs::path(path).extension() == ".pts" ? read_pts_sample(path) : read_sample(path);
}

}  // namespace shr
