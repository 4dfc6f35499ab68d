// Fitting a model's shape and pose to 2D landmarks, as eos does (Huber et al., "A
// Multiresolution 3D Morphable Face Model and Fitting Framework"): alternate the
// weak-perspective pose, the contour correspondences of that pose (landmark marching), the
// identity coefficients and the expression coefficients, each coefficient step a linear
// least-squares fit regularised by the model's prior N(0, I) on its coefficients.
#pragma once

#include <Eigen/Core>
#include <array>

#include "shr/model/face_model.h"
#include "shr/model/weak_perspective.h"

namespace shr {

// The 2D positions to fit, in image pixels, and how much each counts (>= 0; 0 ignores the
// point, e.g. an occluded FP, which may then be NaN). Empty weights mean 1 for every point; empty NFPs (2 x 0, with
// empty NFP weights) fit the FPs alone.
struct LandmarkTargets {
  Eigen::Matrix2Xf fps;   // 2 x 19
  Eigen::Matrix2Xf nfps;  // 2 x 21, or 2 x 0
  Eigen::VectorXf fp_weights;
  Eigen::VectorXf nfp_weights;
};

// The regulariser weights are the variance, in mm² of the model, of a landmark's position
// error (per unit weight) against the prior's unit variance per coefficient: residuals are
// measured in model millimetres (pixels / scale), so the same λ suits any image size.
// Defaults, measured on 24 ICT-FaceKit faces of known shape (alpha ~ N(0, I), beta ~
// N(0, 0.25 I)) at yaw up to 60° with Gaussian landmark noise of 2 % of ω (about a 300-W
// annotation's scatter; some 2.6 mm here), scored by the mean vertex error after similarity
// alignment (the mean shape: 6.1 mm): λ_id = λ_exp = 2 (σ² of the noise alone) gives
// 6.2 mm, the fit following the noise; 10 / 30 gives 4.8; 30 / 30 gives 4.5, and 100 or
// 300 no better (4.4), while the fit's reprojection error keeps rising. Without noise
// 30 / 30 gives 4.2 mm. Ten rounds instead of five gain 0.3 mm.
struct ShapeFitSettings {
  int iterations = 5;  // pose -> contour -> identity -> expression rounds
  float identity_regulariser = 30.0f;
  float expression_regulariser = 30.0f;
};

struct ShapeFit {
  WeakPerspective pose;
  Eigen::VectorXf identity;    // the model's identity size (empty without a basis)
  Eigen::VectorXf expression;  // likewise
  Eigen::Matrix3Xf vertices;   // model.shape(identity, expression)
  std::array<int, kNumNFPs> nfp_vertex{};  // the NFPs' vertices, marched for `pose`
  Eigen::VectorXf fp_error;    // 19: pixels from each projected FP to its target (NaN: none)
  Eigen::VectorXf nfp_error;   // 21 (0 without NFP targets)
  float mean_error = 0;        // pixels: the mean over the points of positive weight
};

// Throws std::invalid_argument naming what is wrong: sizes other than the above, non-finite
// positions or weights, negative weights, fewer than 4 points of positive weight, settings
// out of range (iterations < 1, negative regulariser weights), or a degenerate pose.
ShapeFit fit_shape(const FaceModel& model, const LandmarkTargets& targets,
                   const ShapeFitSettings& settings = {});

}  // namespace shr
