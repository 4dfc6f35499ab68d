#include "shr/registration/inner_loop_floor.h"

#include <stdexcept>

#include "shr/registration/state_descriptor.h"

namespace shr {

FloorRun run_inner_loop_floor(const RegistrationModel& model, const ScoreMaps& maps,
                              const Trace& trace, Policy& policy, const RefinementParams& params,
                              float step) {
  if (trace.moves.empty())
    throw std::invalid_argument("inner-loop floor: trace of " + trace.sample_id + " has no moves");
  const std::function<float(Action)> no_look_ahead = [](Action) { return 0.0f; };
  std::mt19937_64 rng(params.seed);
  Eigen::Matrix2Xf sps = trace.init.positions;
  Hypothesis projected;
  Eigen::VectorXf tau(kStateSize);
  FloorRun run;
  const int n = static_cast<int>(params.sp_fps.size());
  for (int it = 0; it < params.iterations; ++it) {
    for (int j = 0; j < n; ++j) {
      sps = trace.init.positions;
      policy.begin(j);
      for (int t = 0; t < params.steps; ++t) {
        const WeakPerspective pose =
            fit_hypothesis(model, params.sp_fps, sps, trace.detected_fps, trace.visible);
        project_hypothesis(model, pose, projected);
        run.score_sum += alignment_score(maps, projected, trace.visible, params.weights).s;
        state_descriptor(maps, projected, trace.visible, tau);
        sps.col(j) += action_offset(policy.decide({tau, no_look_ahead}, rng).action, step);
        ++run.moves;
      }
    }
  }
  return run;
}

}  // namespace shr
