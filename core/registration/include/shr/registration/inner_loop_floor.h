// The floor of the refinement's inner loop (issue 17), what `shr bench` measures a
// registration against: per move, only the work no refinement can skip — one policy step on
// τ, one fit of P_h to x_h, one projection, and the samples of the score and of τ — on
// buffers made once, recording nothing. The SPs move as the policy says, T1 steps a run,
// N runs an iteration, T2 iterations, each run from the initial SPs (no best-so-far seeding:
// that is the refinement's bookkeeping).
#pragma once

#include "shr/registration/refinement.h"

namespace shr {

struct FloorRun {
  int moves = 0;
  double score_sum = 0;  // of every move's s: keeps the work observable
};

// The moves from `trace`'s initial SPs, visibility and detections (a registration of the
// same input), with `policy`. Throws std::invalid_argument when the trace has no moves.
FloorRun run_inner_loop_floor(const RegistrationModel& model, const ScoreMaps& maps,
                              const Trace& trace, Policy& policy, const RefinementParams& params,
                              float step);

}  // namespace shr
