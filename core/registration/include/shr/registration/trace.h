// A Trace: everything one registration computed, move by move, for the viewer to replay
// and for researchers to analyse. Serialised as JSON next to the sample (trace_io.h).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "shr/model/weak_perspective.h"
#include "shr/registration/alignment_score.h"
#include "shr/registration/policy.h"

namespace shr {

struct Move {
  int iteration = 0, sp = 0, step = 0;  // 0-based; step 1..T1 within the SP's run
  Eigen::VectorXf state;                // τ before the move
  std::array<float, kNumActions> probabilities{};
  Action action = Action::Up;
  Eigen::Matrix2Xf sp_positions;  // all SPs after the move, 2 x N
  WeakPerspective pose;           // P_h after the move
  AlignmentScore score;
  float reward = 0;  // s - s^{j,0}, the score at the start of this SP's run
  // Its hypothesis's points were degenerate (weak_perspective.h): no pose, s and reward -inf.
  bool skipped = false;
};

struct ScoredPose {
  WeakPerspective pose;
  AlignmentScore score;
  bool valid = false;  // false when too few points, or degenerate ones, were left to fit a pose
  // FP(All)'s pose and score stand in: fewer than 4 points were judged visible for this one,
  // or they were degenerate.
  bool fallback = false;
  // Its points were enough but nearly coplanar or collinear: it was skipped (not valid, or
  // FP(All)'s where it fell back).
  bool degenerate = false;
};

// Why a hypothesis has no pose of its own, as the command line and the viewer say it.
inline const char* unfitted_reason(const ScoredPose& p) {
  return p.degenerate ? "its points are degenerate (nearly coplanar or collinear)"
                      : "fewer than 4 FPs judged visible";
}

struct SpInitialisation {
  std::string method;                       // "reprojection", "retrieval" or "detections"
  Eigen::Matrix2Xf positions;               // 2 x N, x_c^0
  std::vector<Eigen::Matrix2Xf> retrieved;  // the retrieved shapes aligned to x_v (2 x 19 each)
  Eigen::Matrix2Xf median;                  // their median (retrieval only)
  float yaw = 0;                            // the head pose estimate that chose the method
};

// Beyond the paper (registered_shape.h): the model's shape fitted to the registered
// hypothesis's visible FPs and SPs, and its FPs in the image (which replace those judged
// occluded in FP-net+SHR's landmarks).
struct RegisteredShape {
  Eigen::VectorXf identity, expression;  // the model's coefficients (empty: no basis)
  WeakPerspective pose;
  Eigen::Matrix2Xf fps;  // 2 x 19
};

struct Trace {
  std::string sample_id, policy;
  std::vector<int> sp_fps;              // which FPs the SPs stand for
  Eigen::Matrix2Xf detected_fps;        // x_a: FP-net's prediction (each map's maximum), 2 x 19
  std::array<bool, kNumFPs> visible{};  // the visibility decisions
  std::array<float, kNumFPs> occlusion_ratio{};  // p(occluded) / p(visible) per FP
  std::array<float, kNumFPs> f1{}, f2{};          // the visibility features per FP
  SpInitialisation init;
  ScoredPose fp_all, fp_vis;  // the baselines: P from all detected FPs, from the visible ones
  ScoredPose initial;         // x_h with the initial SPs
  std::vector<Move> moves;    // N · T1 · T2 of them; none when the initial one fell back
  int best_move = -1;         // index into moves; -1: the initial hypothesis was never beaten
  ScoredPose best;
  std::optional<RegisteredShape> shape;  // with RefinementParams::fit_shape
};

// The SPs of the best hypothesis: after its move, or where they started.
inline const Eigen::Matrix2Xf& best_sp_positions(const Trace& t) {
  return t.best_move >= 0 ? t.moves[static_cast<size_t>(t.best_move)].sp_positions : t.init.positions;
}

}  // namespace shr
