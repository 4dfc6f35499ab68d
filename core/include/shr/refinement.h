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

#include "shr/alignment_score.h"
#include "shr/hypothesis.h"
#include "shr/policy.h"
#include "shr/sensible_points.h"
#include "shr/trace.h"
#include "shr/visibility.h"

namespace shr {

struct RefinementParams {
  int iterations = 4;           // T2
  int steps = 30;               // T1
  float step_fraction = 0.01f;  // ε2: a move is ε2 · ω pixels
  ScoreWeights weights;
  float blur = kDefaultScoreBlur;
  std::vector<int> sp_fps = default_sp_fps();
  float retrieval_yaw = kRetrievalYaw;
  uint64_t seed = 0;  // for stochastic policies
};

struct RegistrationInput {
  const Sample& sample;  // needs H_a and H_b
  const RegistrationModel& model;
  const VisibilityModel& visibility;
  const ReferenceDatabase* references = nullptr;
  RetrievalFeature feature = map_window_feature;  // the one `references` was built with
};

// Throws std::invalid_argument for a sample without maps, bad parameters, or maps from
// which no pose can be fitted at all.
Trace refine(const RegistrationInput& input, Policy& policy, const RefinementParams& params = {});

}  // namespace shr
