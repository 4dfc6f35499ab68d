// A dense 3D face model (the paper's Y_3D): a mean shape, optional linear identity and
// expression bases, triangles, and the table that maps the FP-19 / NFP-21 layouts onto it.
//
// Units and axes are normalised on load, whatever the source: millimetres, x to the
// subject's left, y up, z out of the face (towards a frontal camera), origin where the
// source had it. Loaders convert (MediaPipe's centimetres are scaled by 10).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "shr/model/landmark_layout.h"

namespace shr {

// A linear basis: shape = mean + basis * (sqrt(variance) .* coefficients); basis columns are
// stored as given by the source (unit norm for BFM2017, for BFM2009 too once its standard
// deviations are squared into variances).
struct LinearBasis {
  Eigen::MatrixXf basis;           // 3N x K, vertex-major (x0 y0 z0 x1 ...)
  Eigen::VectorXf variance;        // K
  std::vector<std::string> names;  // optional (expression blendshape names)
  int size() const { return static_cast<int>(variance.size()); }
};

// The FP and NFP correspondences on one model. An FP is the mean of its vertices (one for
// most, several for the eye and mouth centres). A nose-ridge NFP has one vertex; a contour
// NFP has a candidate vertex line, ordered from the face towards the back of the head, on
// which landmark marching picks the silhouette vertex for each pose (see contour.h).
struct LandmarkTable {
  std::array<std::vector<int>, kNumFPs> fp;
  std::array<std::vector<int>, kNumNFPs> nfp;
  std::vector<int> ibug68;  // the source correspondences, 0-based vertex ids

  // Throws std::invalid_argument naming the first entry that is empty or out of range.
  void validate(int vertex_count, const std::string& where) const;
};

struct FaceModel {
  std::string name;
  std::string source;          // the file it was loaded from
  Eigen::Matrix3Xf mean;       // 3 x N, millimetres
  Eigen::Matrix3Xi triangles;  // 3 x M, 0-based, winding as in the source
  std::optional<LinearBasis> identity;
  std::optional<LinearBasis> expression;
  std::optional<Eigen::Matrix3Xf> color;  // per-vertex RGB in [0, 1], when the source has it
  LandmarkTable landmarks;

  int vertex_count() const { return static_cast<int>(mean.cols()); }
  int triangle_count() const { return static_cast<int>(triangles.cols()); }

  // mean + identity(alpha) + expression(beta); empty coefficient vectors mean zero.
  // Throws std::invalid_argument when a vector is longer than its basis.
  Eigen::Matrix3Xf shape(const Eigen::VectorXf& alpha = {}, const Eigen::VectorXf& beta = {}) const;

  // The 3D FPs (the paper's y_a) of a shape: 3 x 19.
  Eigen::Matrix3Xf fp_points(const Eigen::Matrix3Xf& vertices) const;

  // Checks the invariants every loader must establish; throws std::invalid_argument.
  void validate() const;
};

// Builds the landmark table from the 68 iBUG vertex ids and, optionally, the model's jaw
// lines (subject's right and left; see landmark_sidecar.h). Throws std::invalid_argument on
// ids outside the mesh.
LandmarkTable make_landmark_table(const std::vector<int>& ibug68, const Eigen::Matrix3Xf& mean,
                                  const std::vector<int>& jaw_right = {},
                                  const std::vector<int>& jaw_left = {});

}  // namespace shr
