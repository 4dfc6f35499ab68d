#include "shr/registration/refinement.h"

#include <limits>
#include <optional>
#include <stdexcept>

#include "shr/registration/move_alternatives.h"
#include "shr/registration/registered_shape.h"
#include "shr/registration/state_descriptor.h"

namespace shr {

namespace {

// Fits and scores a hypothesis; invalid (score -inf) when too few points remain.
class Scorer {
 public:
  Scorer(const RegistrationInput& in, const ScoreMaps& maps, const Trace& trace,
         const RefinementParams& p)
      : in_(in), maps_(maps), trace_(trace), params_(p) {}

  ScoredPose score(const Eigen::Matrix2Xf& sps) const {
    return score_hypothesis(in_.model, maps_, query(sps), params_.weights);
  }

  // The hypothesis after SP `j` of `sps` takes action `a` (move_alternatives.h).
  ScoredPose score_move(const Eigen::Matrix2Xf& sps, int j, float step, Action a) const {
    return shr::score_move(in_.model, maps_, {query(sps), j, step}, a, params_.weights);
  }

  ScoredPose baseline(const std::array<bool, kNumFPs>& use) const {
    const std::vector<int> no_sps;
    const Eigen::Matrix2Xf none(2, 0);
    return score_hypothesis(in_.model, maps_, {no_sps, none, trace_.detected_fps, use, trace_.visible},
                            params_.weights);
  }

  Eigen::VectorXf state(const ScoredPose& h) const {
    if (!h.valid) return Eigen::VectorXf::Zero(kStateSize);
    return state_descriptor(maps_, project_hypothesis(in_.model, h.pose), trace_.visible);
  }

 private:
  HypothesisQuery query(const Eigen::Matrix2Xf& sps) const {
    return {params_.sp_fps, sps, trace_.detected_fps, trace_.visible, trace_.visible};
  }

  const RegistrationInput& in_;
  const ScoreMaps& maps_;
  const Trace& trace_;
  const RefinementParams& params_;
};

void check(const RefinementParams& p) {
  if (p.iterations < 1 || p.steps < 1 || !(p.step_fraction > 0) || p.sp_fps.empty()) {
    throw std::invalid_argument("refinement: T1, T2, ε2 must be positive and there must be SPs");
  }
  for (int k : p.sp_fps) {
    if (k < 0 || k >= kNumFPs)
      throw std::invalid_argument("refinement: SP FP " + std::to_string(k) + " is not an FP");
  }
}

// A hypothesis with too few visible points to fit is answered by FP(All), and says so.
ScoredPose or_fp_all(const ScoredPose& p, const ScoredPose& fp_all) {
  if (p.valid) return p;
  ScoredPose f = fp_all;
  f.fallback = true;
  return f;
}

// The N · T1 · T2 moves of Algorithm 1, from the initial hypothesis.
void run_moves(const RegistrationInput& in, Policy& policy, const RefinementParams& params,
               const Scorer& scorer, Trace& trace) {
  const float step = params.step_fraction * in.sample.omega();
  std::mt19937_64 rng(params.seed);
  Eigen::Matrix2Xf seed_positions = trace.init.positions;
  const int n = static_cast<int>(params.sp_fps.size());
  trace.moves.reserve(static_cast<size_t>(params.iterations * params.steps * n));
  for (int it = 0; it < params.iterations; ++it) {
    for (int j = 0; j < n; ++j) {
      Eigen::Matrix2Xf sps = seed_positions;
      ScoredPose current = scorer.score(sps);
      const float s0 = current.score.s;  // s^{j,0}
      policy.begin(j);
      for (int t = 1; t <= params.steps; ++t) {
        Move m;
        m.iteration = it, m.sp = j, m.step = t;
        m.state = scorer.state(current);
        // What the policy looked ahead at is kept: the move it picks is not scored twice.
        std::array<std::optional<ScoredPose>, kNumActions> looked_at;
        const std::function<float(Action)> score_after = [&](Action a) {
          looked_at[static_cast<int>(a)] = scorer.score_move(sps, j, step, a);
          return looked_at[static_cast<int>(a)]->score.s;
        };
        const PolicyDecision d = policy.decide({m.state, score_after}, rng);
        m.probabilities = d.probabilities;
        m.action = d.action;
        sps.col(j) += action_offset(d.action, step);
        const auto& seen = looked_at[static_cast<int>(d.action)];
        current = seen ? *seen : scorer.score(sps);
        m.sp_positions = sps;
        m.pose = current.pose;
        m.score = current.score;
        m.reward = current.score.s - s0;
        if (current.valid && current.score.s > trace.best.score.s) {
          trace.best = current;
          trace.best_move = static_cast<int>(trace.moves.size());
        }
        trace.moves.push_back(std::move(m));
      }
    }
    if (trace.best_move >= 0) seed_positions = trace.moves[trace.best_move].sp_positions;
  }
}

}  // namespace

ScoredPose score_hypothesis(const RegistrationModel& model, const ScoreMaps& maps,
                            const HypothesisQuery& q, const ScoreWeights& weights) {
  ScoredPose r;
  try {
    r.pose = fit_hypothesis(model, q.sp_fps, q.sp_positions, q.detected, q.fit_with);
  } catch (const std::invalid_argument&) {
    r.score.s = -std::numeric_limits<float>::infinity();
    return r;
  }
  r.score = alignment_score(maps, project_hypothesis(model, r.pose), q.visible, weights);
  r.valid = true;
  return r;
}

Trace refine(const RegistrationInput& in, Policy& policy, const RefinementParams& params) {
  check(params);
  const ScoreMaps maps = ScoreMaps::from(in.sample, params.blur);
  Trace trace;
  trace.sample_id = in.sample.id;
  trace.policy = policy.name();
  trace.sp_fps = params.sp_fps;
  trace.detected_fps = detected_fps(*in.sample.fp_maps);
  const VisibilityResult vis = infer_visibility(in.visibility, *in.sample.fp_maps);
  trace.visible = vis.visible;
  trace.occlusion_ratio = vis.occlusion_ratio;
  for (int k = 0; k < kNumFPs; ++k)
    trace.f1[k] = vis.features[k].f1, trace.f2[k] = vis.features[k].f2;

  const Scorer scorer(in, maps, trace, params);
  std::array<bool, kNumFPs> all;
  all.fill(true);
  trace.fp_all = scorer.baseline(all);
  if (!trace.fp_all.valid) {
    throw std::invalid_argument("sample " + in.sample.id +
                                ": no pose fits even all 19 detected FPs (the FP maps are degenerate)");
  }
  trace.fp_vis = or_fp_all(scorer.baseline(trace.visible), trace.fp_all);
  trace.init = initialise_sps({in.model, trace.detected_fps, trace.visible, params.sp_fps,
                               in.sample, in.references, params.retrieval_yaw,
                               in.feature || !in.references ? in.feature
                                                            : retrieval_feature(in.references->feature)});
  trace.initial = or_fp_all(scorer.score(trace.init.positions), trace.fp_all);
  trace.best = trace.initial;
  if (!trace.initial.fallback) run_moves(in, policy, params, scorer, trace);
  if (params.fit_shape) trace.shape = fit_registered_shape(in.model, trace, params.shape);
  return trace;
}

}  // namespace shr
