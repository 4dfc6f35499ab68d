#include "shr/registration/move_alternatives.h"

#include <stdexcept>
#include <string>

namespace shr {

ScoredPose score_move(const RegistrationModel& model, const ScoreMaps& maps, const MoveQuery& q,
                      Action a, const ScoreWeights& weights, Hypothesis& projected) {
  if (q.sp < 0 || q.sp >= q.before.sp_positions.cols()) {
    throw std::invalid_argument("move: SP " + std::to_string(q.sp) + " is not one of the " +
                                std::to_string(q.before.sp_positions.cols()) + " SPs");
  }
  Eigen::Matrix2Xf moved = q.before.sp_positions;
  moved.col(q.sp) += action_offset(a, q.step);
  return score_hypothesis(model, maps,
                          {q.before.sp_fps, moved, q.before.detected, q.before.fit_with,
                           q.before.visible},
                          weights, projected);
}

ScoredPose score_move(const RegistrationModel& model, const ScoreMaps& maps, const MoveQuery& q,
                      Action a, const ScoreWeights& weights) {
  Hypothesis projected;
  return score_move(model, maps, q, a, weights, projected);
}

Action MoveAlternatives::best() const {
  std::array<float, kNumActions> s{};
  for (int a = 0; a < kNumActions; ++a) s[a] = after[a].score.s;
  return best_action(s);
}

MoveAlternatives move_alternatives(const RegistrationModel& model, const ScoreMaps& maps,
                                   const MoveQuery& q, const ScoreWeights& weights) {
  MoveAlternatives m;
  m.before = score_hypothesis(model, maps, q.before, weights);
  for (int a = 0; a < kNumActions; ++a)
    m.after[a] = score_move(model, maps, q, static_cast<Action>(a), weights);
  return m;
}

Eigen::Matrix2Xf positions_before(const Move& move, float step) {
  if (move.sp < 0 || move.sp >= move.sp_positions.cols())
    throw std::invalid_argument("move: SP " + std::to_string(move.sp) + " is not one of its SPs");
  Eigen::Matrix2Xf p = move.sp_positions;
  p.col(move.sp) -= action_offset(move.action, step);
  return p;
}

}  // namespace shr
