#include "shr/registration/sensible_points.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "shr/common/json_file.h"
#include "shr/common/limits.h"
#include "shr/common/load_once.h"
#include "shr/registration/visibility.h"

namespace shr {

namespace {

constexpr int kAxisFps[] = {kNoseTipFp, 16, kChinFp};  // nose tip, mouth centre, chin
constexpr int kCells = 5;

// The window of `map` (a quarter of its side) around a map point, averaged to 5x5.
void add_window(Eigen::VectorXf& f, int& at, const cv::Mat& map, const Eigen::Vector2f& centre) {
  const float half = 0.125f * static_cast<float>(map.cols);
  const float cell = 2.0f * half / kCells;
  for (int cy = 0; cy < kCells; ++cy) {
    for (int cx = 0; cx < kCells; ++cx) {
      float sum = 0;
      for (int sy = 0; sy < 2; ++sy) {
        for (int sx = 0; sx < 2; ++sx) {
          const Eigen::Vector2f p =
              centre + Eigen::Vector2f(-half + (cx + 0.25f + 0.5f * sx) * cell,
                                       -half + (cy + 0.25f + 0.5f * sy) * cell);
          sum += sample_bilinear(map, p);
        }
      }
      f[at++] = 0.25f * sum;
    }
  }
}

// The head pose of x_v; none when the visible FPs are degenerate (weak_perspective.h).
std::optional<WeakPerspective> visible_head_pose(const SpInitInput& in) {
  try {
    return fit_hypothesis(in.model, {}, Eigen::Matrix2Xf(2, 0), in.detected, in.visible);
  } catch (const DegenerateFit&) {
    return std::nullopt;
  }
}

WeakPerspective all_detections_head_pose(const SpInitInput& in) {
  std::array<bool, kNumFPs> all;
  all.fill(true);
  return fit_hypothesis(in.model, {}, Eigen::Matrix2Xf(2, 0), in.detected, all);
}

}  // namespace

Eigen::VectorXf map_window_feature(const Sample& sample) {
  if (!sample.fp_maps || !sample.nfp_maps) {
    throw std::invalid_argument("sample " + sample.id +
                                ": the retrieval feature needs H_a and H_b");
  }
  const ConfidenceMaps& fp_maps = *sample.fp_maps;
  const ConfidenceMaps& nfp_maps = *sample.nfp_maps;
  const cv::Mat fp_max = fp_maps.maximum(), nfp_sum = nfp_maps.sum();
  const Eigen::Matrix2Xf detected = detected_fps(fp_maps);
  Eigen::VectorXf f(static_cast<Eigen::Index>(std::size(kAxisFps)) * 2 * kCells * kCells);
  int at = 0;
  for (int k : kAxisFps) {
    add_window(f, at, fp_max, fp_maps.to_map(detected.col(k)));
    add_window(f, at, nfp_sum, nfp_maps.to_map(detected.col(k)));
  }
  return f;
}

Eigen::VectorXf fp_net_feature(const Sample& s) {
  if (!s.fp_feature.size())
    throw std::invalid_argument("sample " + s.id + " has no FP-net feature (its maps were not made "
                                "by an FP-net with a feature output)");
  return s.fp_feature;
}

std::shared_ptr<const ReferenceDatabase> maps_reference_database(const Sample& sample) {
  const std::string path = maps_provenance(sample, "references");
  if (path.empty()) return nullptr;
  return load_once<ReferenceDatabase>(path, load_reference_database);
}

RetrievalFeature retrieval_feature(const std::string& name) {
  if (name == "map-window") return map_window_feature;
  if (name == "fp-net") return fp_net_feature;
  throw std::invalid_argument("no retrieval feature '" + name + "' (map-window or fp-net)");
}

ReferenceDatabase build_reference_database(const std::vector<Sample>& samples,
                                           const std::string& feature) {
  ReferenceDatabase db = build_reference_database(samples, retrieval_feature(feature));
  db.feature = feature;
  return db;
}

ReferenceDatabase build_reference_database(const std::vector<Sample>& samples,
                                           const RetrievalFeature& feature) {
  ReferenceDatabase db;
  db.feature = "custom";
  for (const Sample& s : samples) {
    if (!s.fp_maps || !s.nfp_maps || !s.truth) continue;
    db.features.push_back(feature(s));
    db.shapes.push_back(s.truth->fps);
  }
  if (db.shapes.empty())
    throw std::invalid_argument("reference database: no sample has maps and true FPs");
  return db;
}

void save_reference_database(const ReferenceDatabase& db, const std::string& path) {
  nlohmann::json refs = nlohmann::json::array();
  for (int i = 0; i < db.size(); ++i) {
    nlohmann::json shape = nlohmann::json::array();
    for (int k = 0; k < kNumFPs; ++k) shape.push_back({db.shapes[i](0, k), db.shapes[i](1, k)});
    // Four decimals: features of FP-net's layers are activations of order 1, and a database
    // of a thousand 1,024-value features stays a few megabytes.
    std::vector<double> f(db.features[i].size());
    for (size_t j = 0; j < f.size(); ++j) f[j] = std::round(db.features[i][j] * 1e4) / 1e4;
    refs.push_back({{"feature", f},
                    {"fp", shape}});
  }
  if (db.feature == "custom")
    throw std::invalid_argument(path + ": a database of a custom feature cannot be saved");
  write_json_file(path, {{"format", "shr-references"}, {"version", 1}, {"feature", db.feature},
                         {"references", refs}});
}

ReferenceDatabase load_reference_database(const std::string& path) {
  const JsonDocument doc = read_json_file(path, "the reference database");
  const JsonValue root = doc.root();
  check_format(root, "shr-references", 1);
  ReferenceDatabase db;
  db.feature = "map-window";  // files before the field had that one
  if (const auto feature = root.find("feature")) {
    db.feature = feature->text();
    try {
      retrieval_feature(db.feature);
    } catch (const std::invalid_argument& e) {
      feature->fail(std::string("is unknown: ") + e.what());
    }
  }
  for (const JsonValue& r : root.at("references").elements_at_most(limits::kMaxReferenceShapes)) {
    // Retrieval compares features element by element: every one as long as the first.
    db.features.push_back(r.at("feature").vector(db.features.empty() ? -1 : static_cast<int>(db.features[0].size())));
    db.shapes.push_back(r.at("fp").points(kNumFPs));
  }
  if (db.shapes.empty()) root.fail("holds no references");
  return db;
}

Eigen::Matrix2Xf align_similarity(const Eigen::Matrix2Xf& from, const Eigen::Matrix2Xf& to,
                                  const Eigen::Matrix2Xf& points) {
  const Eigen::Vector2f mf = from.rowwise().mean(), mt = to.rowwise().mean();
  const Eigen::Matrix2Xf a = from.colwise() - mf, b = to.colwise() - mt;
  const Eigen::JacobiSVD<Eigen::Matrix2f> svd(b * a.transpose(),
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix2f d = Eigen::Matrix2f::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(1, 1) = -1;  // no mirror
  const Eigen::Matrix2f r = svd.matrixU() * d * svd.matrixV().transpose();
  const float var = a.squaredNorm();
  const float s = var > 0 ? (svd.singularValues().asDiagonal() * d).trace() / var : 1.0f;
  return ((s * r) * (points.colwise() - mf)).colwise() + mt;
}

SpInitialisation initialise_sps(const SpInitInput& in) {
  const int n_visible = static_cast<int>(std::count(in.visible.begin(), in.visible.end(), true));
  std::optional<WeakPerspective> head;
  if (n_visible >= 4) head = visible_head_pose(in);
  const bool of_visible = head.has_value();
  if (!head) head = all_detections_head_pose(in);
  SpInitialisation init;
  init.yaw = head->angles()[0];
  init.positions.resize(2, static_cast<Eigen::Index>(in.sp_fps.size()));
  const bool retrieve = in.references && in.references->size() > 0 &&
                        std::abs(init.yaw) > in.retrieval_yaw && n_visible >= 2;
  if (!retrieve) {
    init.method = of_visible ? "reprojection" : "reprojection of all detections";
    const Eigen::Matrix2Xf projected = head->project(in.model.fps);
    for (size_t j = 0; j < in.sp_fps.size(); ++j)
      init.positions.col(static_cast<Eigen::Index>(j)) = projected.col(in.sp_fps[j]);
    return init;
  }
  init.method = "retrieval";
  const Eigen::VectorXf f = in.feature(in.sample);
  std::vector<std::pair<float, int>> nearest;
  for (int i = 0; i < in.references->size(); ++i)
    nearest.emplace_back((in.references->features[i] - f).squaredNorm(), i);
  const int k = std::min(kRetrievedShapes, in.references->size());
  std::partial_sort(nearest.begin(), nearest.begin() + k, nearest.end());
  Eigen::Matrix2Xf to(2, n_visible);
  std::vector<int> vis;
  for (int i = 0; i < kNumFPs; ++i) {
    if (in.visible[i])
      to.col(static_cast<Eigen::Index>(vis.size())) = in.detected.col(i), vis.push_back(i);
  }
  for (int r = 0; r < k; ++r) {
    const Eigen::Matrix2Xf& shape = in.references->shapes[nearest[r].second];
    Eigen::Matrix2Xf from(2, n_visible);
    for (size_t i = 0; i < vis.size(); ++i)
      from.col(static_cast<Eigen::Index>(i)) = shape.col(vis[i]);
    init.retrieved.push_back(align_similarity(from, to, shape));
  }
  init.median.resize(2, kNumFPs);
  std::vector<float> values(k);
  for (int c = 0; c < 2; ++c) {
    for (int p = 0; p < kNumFPs; ++p) {
      for (int r = 0; r < k; ++r) values[r] = init.retrieved[r](c, p);
      std::nth_element(values.begin(), values.begin() + k / 2, values.end());
      init.median(c, p) = values[k / 2];
    }
  }
  for (size_t j = 0; j < in.sp_fps.size(); ++j)
    init.positions.col(static_cast<Eigen::Index>(j)) = init.median.col(in.sp_fps[j]);
  return init;
}

}  // namespace shr
