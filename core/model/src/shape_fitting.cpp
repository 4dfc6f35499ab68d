#include "shr/model/shape_fitting.h"

#include <Eigen/Cholesky>
#include <stdexcept>
#include <string>
#include <vector>

#include "shr/model/contour.h"

namespace shr {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("shape fit: " + what);
}

Eigen::VectorXf weights_or_ones(const Eigen::VectorXf& w, Eigen::Index n, const char* what) {
  require(w.size() == 0 || w.size() == n, std::string(what) + " weights: " +
                                              std::to_string(w.size()) + " given for " +
                                              std::to_string(n) + " points");
  return w.size() ? w : Eigen::VectorXf::Ones(n);
}

// The targets as one list, FPs then NFPs, with their weights; checks them.
struct Targets {
  Eigen::Matrix2Xf given;  // as given
  Eigen::Matrix2Xf image;  // as fitted: points that do not count set to 0 when not finite
  Eigen::VectorXf weights;
  bool nfps = false;
};

Targets gather(const LandmarkTargets& t) {
  require(t.fps.cols() == kNumFPs, std::to_string(t.fps.cols()) + " FPs, expected " +
                                       std::to_string(kNumFPs));
  require(t.nfps.cols() == kNumNFPs || t.nfps.cols() == 0,
          std::to_string(t.nfps.cols()) + " NFPs, expected " + std::to_string(kNumNFPs) +
              " or none");
  Targets out;
  out.nfps = t.nfps.cols() > 0;
  const Eigen::Index n = kNumFPs + t.nfps.cols();
  out.image.resize(2, n);
  out.image << t.fps, t.nfps;
  const Eigen::VectorXf fp_weights = weights_or_ones(t.fp_weights, kNumFPs, "FP");
  const Eigen::VectorXf nfp_weights = weights_or_ones(t.nfp_weights, t.nfps.cols(), "NFP");
  out.weights.resize(n);
  out.weights << fp_weights, nfp_weights;
  require(out.weights.allFinite() && (out.weights.array() >= 0).all(),
          "weights must be finite and >= 0");
  const auto used = (out.weights.array() > 0).count();
  require(used >= 4, std::to_string(used) + " points of positive weight, at least 4 are needed");
  // A point that does not count may be missing (NaN); the weak-perspective fit takes none.
  out.given = out.image;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (out.image.col(i).allFinite()) continue;
    const std::string name =
        i < kNumFPs ? "FP " + std::to_string(i) : "NFP " + std::to_string(i - kNumFPs);
    require(out.weights[i] == 0, name + " is NaN or Inf but has weight " +
                                     std::to_string(out.weights[i]));
    out.image.col(i).setZero();
  }
  return out;
}

// The vertices each target point is the mean of: the FPs' own, then each NFP's marched one.
std::vector<std::vector<int>> point_vertices(const FaceModel& model,
                                             const std::array<int, kNumNFPs>& nfp_vertex,
                                             bool nfps) {
  std::vector<std::vector<int>> ids(model.landmarks.fp.begin(), model.landmarks.fp.end());
  if (nfps) {
    for (int v : nfp_vertex) ids.push_back({v});
  }
  return ids;
}

Eigen::Matrix3Xf points_of(const Eigen::Matrix3Xf& vertices,
                           const std::vector<std::vector<int>>& ids) {
  Eigen::Matrix3Xf p = Eigen::Matrix3Xf::Zero(3, static_cast<Eigen::Index>(ids.size()));
  for (size_t i = 0; i < ids.size(); ++i) {
    for (int v : ids[i]) p.col(i) += vertices.col(v);
    p.col(i) /= static_cast<float>(ids[i].size());
  }
  return p;
}

// Refits the coefficients `c` of `basis` with the rest of the shape fixed: with M the pose's
// linear part (s times orthonormal rows), point i moves by M B_i c, where B_i is the mean of
// its vertices' scaled basis rows. Minimises sum_i w_i |(x_i - t - M y0_i - M B_i c) / s|^2
// + lambda |c|^2, y0 the points without this basis' part.
void fit_coefficients(const LinearBasis& basis, const Eigen::Matrix3Xf& vertices,
                      const std::vector<std::vector<int>>& ids, const Targets& targets,
                      const WeakPerspective& pose, float lambda, Eigen::VectorXf& c) {
  const int k = basis.size();
  const Eigen::RowVectorXf sd = basis.variance.cwiseSqrt().transpose();
  const Eigen::Matrix<float, 2, 3> m = pose.matrix().leftCols<3>() / pose.scale;
  const Eigen::Matrix3Xf points = points_of(vertices, ids);
  Eigen::MatrixXf ata = lambda * Eigen::MatrixXf::Identity(k, k);
  Eigen::VectorXf atb = Eigen::VectorXf::Zero(k);
  for (size_t i = 0; i < ids.size(); ++i) {
    const float w = targets.weights[static_cast<Eigen::Index>(i)];
    if (w <= 0) continue;
    Eigen::MatrixXf b = Eigen::MatrixXf::Zero(3, k);
    for (int v : ids[i]) b += basis.basis.middleRows(3 * v, 3);
    b = (b / static_cast<float>(ids[i].size())).array().rowwise() * sd.array();
    const Eigen::MatrixXf a = m * b;
    const Eigen::Vector3f y0 = points.col(i) - b * c;
    const Eigen::Vector2f r =
        (targets.image.col(i) - pose.translation) / pose.scale - m * y0;
    ata += w * a.transpose() * a;
    atb += w * a.transpose() * r;
  }
  c = ata.ldlt().solve(atb);
}

// The pose of `vertices` for the targets, then the contour marched for that pose.
void fit_pose(const FaceModel& model, const Eigen::Matrix3Xf& vertices, const Targets& targets,
              ShapeFit& fit) {
  const auto ids = point_vertices(model, fit.nfp_vertex, targets.nfps);
  fit.pose = fit_weak_perspective(targets.image, points_of(vertices, ids), targets.weights);
  fit.nfp_vertex = march_contour(model, vertices, fit.pose);
}

Eigen::VectorXf zero_coefficients(const std::optional<LinearBasis>& basis) {
  return Eigen::VectorXf::Zero(basis ? basis->size() : 0);
}

}  // namespace

ShapeFit fit_shape(const FaceModel& model, const LandmarkTargets& landmarks,
                   const ShapeFitSettings& settings) {
  require(settings.iterations >= 1, "iterations must be at least 1");
  require(settings.identity_regulariser >= 0 && settings.expression_regulariser >= 0,
          "regulariser weights must be >= 0");
  const Targets targets = gather(landmarks);
  ShapeFit fit;
  fit.identity = zero_coefficients(model.identity);
  fit.expression = zero_coefficients(model.expression);
  fit.vertices = model.mean;
  // The first correspondences: the contour as a frontal face shows it.
  fit.nfp_vertex = march_contour(model, fit.vertices, WeakPerspective{});
  for (int it = 0; it < settings.iterations; ++it) {
    fit_pose(model, fit.vertices, targets, fit);
    const auto ids = point_vertices(model, fit.nfp_vertex, targets.nfps);
    if (model.identity) {
      fit_coefficients(*model.identity, fit.vertices, ids, targets, fit.pose,
                       settings.identity_regulariser, fit.identity);
      fit.vertices = model.shape(fit.identity, fit.expression);
    }
    if (model.expression) {
      fit_coefficients(*model.expression, fit.vertices, ids, targets, fit.pose,
                       settings.expression_regulariser, fit.expression);
      fit.vertices = model.shape(fit.identity, fit.expression);
    }
  }
  // The pose and contour of the final shape, so that what is returned agrees with itself.
  fit_pose(model, fit.vertices, targets, fit);

  const Eigen::VectorXf error =
      (fit.pose.project(points_of(fit.vertices, point_vertices(model, fit.nfp_vertex,
                                                                targets.nfps))) -
       targets.given)
          .colwise()
          .norm();
  fit.fp_error = error.head(kNumFPs);
  fit.nfp_error = error.tail(error.size() - kNumFPs);
  const auto used = targets.weights.array() > 0;
  fit.mean_error = used.select(error.array(), 0.0f).sum() / used.count();
  return fit;
}

}  // namespace shr
