// A move's alternatives (Section 3.4): the hypotheses the four actions of one SP would
// propose from the same hypothesis, fitted and scored as the refinement does. It is what the
// greedy policy compares, and what a researcher compares the policy's choice with.
#pragma once

#include <array>

#include "shr/registration/refinement.h"
#include "shr/registration/trace.h"

namespace shr {

// A move about to be made: from the hypothesis `before` (its SPs at before.sp_positions),
// SP `sp` (a column of before.sp_positions) steps `step` pixels (ε2 · ω).
struct MoveQuery {
  const HypothesisQuery& before;
  int sp = 0;
  float step = 0;
};

// The hypothesis after SP q.sp takes action `a`. Throws std::invalid_argument when q.sp is
// not a column of q.before.sp_positions.
ScoredPose score_move(const RegistrationModel& model, const ScoreMaps& maps, const MoveQuery& q,
                      Action a, const ScoreWeights& weights = {});
// The same, projecting into `projected` (score_hypothesis's buffered form).
ScoredPose score_move(const RegistrationModel& model, const ScoreMaps& maps, const MoveQuery& q,
                      Action a, const ScoreWeights& weights, Hypothesis& projected);

// The action with the highest score, the first on ties: the greedy policy's choice.
Action best_action(const std::array<float, kNumActions>& scores);

struct MoveAlternatives {
  ScoredPose before;                          // the hypothesis the move starts from
  std::array<ScoredPose, kNumActions> after;  // by action (up, down, left, right)
  Action best() const;                        // the greedy policy's choice (first on ties)
};
MoveAlternatives move_alternatives(const RegistrationModel& model, const ScoreMaps& maps,
                                   const MoveQuery& q, const ScoreWeights& weights = {});

// The SP positions `move` started from (its SP stepped back by `step` pixels).
Eigen::Matrix2Xf positions_before(const Move& move, float step);

}  // namespace shr
