// SensiblePoints-based hypothesis refinement (Section 4, Algorithm 1), recorded move by move.
//
// T2 iterations; in each, every SP j in turn is moved T1 steps by the policy while the other
// SPs stay at the iteration's initial positions; each move proposes a hypothesis P_h (fitted
// to x_h = [x_c; x_v]) that is scored. The next iteration starts from the SP positions of the
// best hypothesis so far. The result is the best of all N·T1·T2 hypotheses and the initial
// one (so a registration never ends below its start).
#pragma once

#include <cstdint>
#include <vector>

#include "shr/registration/alignment_score.h"
#include "shr/registration/hypothesis.h"
#include "shr/registration/policy.h"
#include "shr/registration/registered_shape.h"
#include "shr/registration/sensible_points.h"
#include "shr/registration/trace.h"
#include "shr/registration/visibility.h"

namespace shr {

struct RefinementParams {
  int iterations = 4;           // T2
  int steps = 30;               // T1
  float step_fraction = 0.01f;  // ε2: a move is ε2 · ω pixels
  ScoreWeights weights;
  float blur = kDefaultScoreBlur;
  std::vector<int> sp_fps = default_sp_fps();
  float retrieval_yaw = kRetrievalYaw;
  PeakDecoding peak;  // how FP-net's maps become x_a (map_peak.h; the paper: argmax)
  uint64_t seed = 0;  // for stochastic policies
  bool fit_shape = false;  // beyond the paper: registered_shape.h
  ShapeFitSettings shape = registered_shape_settings();
};

// The parameters' ranges, one for every caller (the command line's flags, the Python module's
// settings, refine): far beyond the paper's values, and short of a registration that runs for
// hours or exhausts memory (each move keeps its state: N·T1·T2 moves, at most
// limits::kMaxTraceMoves).
inline constexpr int kMaxIterations = 100;                                 // T2 (the paper's: 4)
inline constexpr int kMaxSteps = 1000;                                     // T1 (the paper's: 30)
inline constexpr float kMinStepFraction = 1e-4f, kMaxStepFraction = 0.5f;  // ε2 (the paper's: 0.01)
inline constexpr float kMaxScoreBlur = 20.0f;   // map pixels: a quarter of the paper's 80-pixel map
inline constexpr float kMaxScoreWeight = 1.0f;  // each λ (tune-lambda searches [0, 1])

// Throws std::invalid_argument naming the first parameter outside its range (as the command
// line and the Python module name it: iterations, steps, step, lambda, blur, sps) and the range.
void validate(const RefinementParams& params);

struct RegistrationInput {
  const Sample& sample;  // needs H_a and H_b
  const RegistrationModel& model;
  const VisibilityModel& visibility;
  const ReferenceDatabase* references = nullptr;
  RetrievalFeature feature = {};  // empty: the one `references` records it was built with
  // H_a and H_b blurred once for the image (ScoreMaps::from with the parameters' blur), so
  // that registering one image several times blurs it once; null: refine blurs them.
  const ScoreMaps* maps = nullptr;
};

// One hypothesis as the refinement scores it: P fitted to the SPs `sp_positions` standing in
// for FPs `sp_fps` and to the `fit_with` FPs at their detections, scored with the `visible`
// split of s1 / s2. Invalid (s = -inf) when fewer than 4 points remain, or when they are
// degenerate (`degenerate` says so; a move to such a hypothesis is skipped). The refinement's
// baselines fit with all or the visible FPs and no SPs; a what-if moves SPs or flips
// visibility decisions.
struct HypothesisQuery {
  const std::vector<int>& sp_fps;
  const Eigen::Matrix2Xf& sp_positions;  // 2 x sp_fps.size()
  const Eigen::Matrix2Xf& detected;      // x_a, 2 x 19
  const std::array<bool, kNumFPs>& fit_with;
  const std::array<bool, kNumFPs>& visible;
};
ScoredPose score_hypothesis(const RegistrationModel& model, const ScoreMaps& maps,
                            const HypothesisQuery& query, const ScoreWeights& weights = {});
// The same, projecting into `projected` (its storage reused), which then holds the
// hypothesis's landmarks for τ: the refinement projects each hypothesis once.
ScoredPose score_hypothesis(const RegistrationModel& model, const ScoreMaps& maps,
                            const HypothesisQuery& query, const ScoreWeights& weights,
                            Hypothesis& projected);

// Throws std::invalid_argument for a sample without maps, bad parameters, input.maps blurred
// otherwise than params.blur, or maps from which no pose can be fitted at all.
Trace refine(const RegistrationInput& input, Policy& policy, const RefinementParams& params = {});

}  // namespace shr
