#include "shr/model/face_model.h"

#include <stdexcept>

#include "shr/common/limits.h"

namespace shr {

namespace {

void add_basis(Eigen::Matrix3Xf& vertices, const std::optional<LinearBasis>& basis,
               const Eigen::VectorXf& coefficients, const char* what) {
  if (coefficients.size() == 0) return;
  if (!basis || coefficients.size() > basis->size()) {
    throw std::invalid_argument(
        std::string(what) + " coefficients: " + std::to_string(coefficients.size()) +
        " given, the model has " + std::to_string(basis ? basis->size() : 0));
  }
  const auto k = coefficients.size();
  const Eigen::VectorXf offset =
      basis->basis.leftCols(k) * (basis->variance.head(k).cwiseSqrt().cwiseProduct(coefficients));
  vertices += Eigen::Map<const Eigen::Matrix3Xf>(offset.data(), 3, vertices.cols());
}

void check_basis(const std::optional<LinearBasis>& basis, int vertex_count, const char* what,
                 const std::string& source) {
  if (!basis) return;
  if (static_cast<size_t>(basis->size()) > limits::kMaxBasisComponents)
    throw std::invalid_argument(source + ": " + what + " basis has " + std::to_string(basis->size()) +
                                " components, more than " + std::to_string(limits::kMaxBasisComponents));
  if (basis->basis.rows() != 3 * vertex_count || basis->basis.cols() != basis->size()) {
    throw std::invalid_argument(
        source + ": " + what + " basis is " + std::to_string(basis->basis.rows()) + "x" +
        std::to_string(basis->basis.cols()) + ", expected " + std::to_string(3 * vertex_count) +
        "x" + std::to_string(basis->size()));
  }
  if (!basis->basis.allFinite() || !basis->variance.allFinite() ||
      (basis->variance.array() < 0).any()) {
    throw std::invalid_argument(source + ": " + what +
                                " basis has non-finite values or negative variances");
  }
}

}  // namespace

void LandmarkTable::validate(int vertex_count, const std::string& where) const {
  auto check = [&](const std::vector<int>& ids, std::string_view name) {
    if (ids.empty()) {
      throw std::invalid_argument(where + ": landmark '" + std::string(name) + "' has no vertex");
    }
    for (int id : ids) {
      if (id < 0 || id >= vertex_count) {
        throw std::invalid_argument(where + ": landmark '" + std::string(name) + "' vertex " +
                                    std::to_string(id) + " is outside [0, " +
                                    std::to_string(vertex_count) + ")");
      }
    }
  };
  for (int i = 0; i < kNumFPs; ++i) check(fp[i], fp_layout()[i].name);
  for (int i = 0; i < kNumNFPs; ++i) check(nfp[i], nfp_layout()[i].name);
}

Eigen::Matrix3Xf FaceModel::shape(const Eigen::VectorXf& alpha, const Eigen::VectorXf& beta) const {
  Eigen::Matrix3Xf vertices = mean;
  add_basis(vertices, identity, alpha, "identity");
  add_basis(vertices, expression, beta, "expression");
  return vertices;
}

Eigen::Matrix3Xf FaceModel::fp_points(const Eigen::Matrix3Xf& vertices) const {
  Eigen::Matrix3Xf points(3, kNumFPs);
  for (int i = 0; i < kNumFPs; ++i) {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (int id : landmarks.fp[i]) sum += vertices.col(id);
    points.col(i) = sum / static_cast<float>(landmarks.fp[i].size());
  }
  return points;
}

void FaceModel::validate() const {
  const int n = vertex_count();
  if (n < 3) throw std::invalid_argument(source + ": the model has no usable vertices");
  if (static_cast<size_t>(n) > limits::kMaxMeshVertices || static_cast<size_t>(triangles.cols()) > limits::kMaxMeshTriangles)
    throw std::invalid_argument(source + ": the model has " + std::to_string(n) + " vertices and " +
                                std::to_string(triangles.cols()) + " triangles, more than " +
                                std::to_string(limits::kMaxMeshVertices) + " and " +
                                std::to_string(limits::kMaxMeshTriangles));
  if (!mean.allFinite()) throw std::invalid_argument(source + ": mean shape has NaN or Inf");
  if (triangles.cols() == 0) throw std::invalid_argument(source + ": the model has no triangles");
  if (triangles.minCoeff() < 0 || triangles.maxCoeff() >= n) {
    throw std::invalid_argument(source + ": a triangle index is outside [0, " + std::to_string(n) +
                                ")");
  }
  check_basis(identity, n, "identity", source);
  check_basis(expression, n, "expression", source);
  if (color && color->cols() != n) {
    throw std::invalid_argument(source + ": color has " + std::to_string(color->cols()) +
                                " vertices, the shape has " + std::to_string(n));
  }
  landmarks.validate(n, source);
}

}  // namespace shr
