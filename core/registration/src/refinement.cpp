#include "shr/registration/refinement.h"

#include <limits>
#include <optional>
#include <stdexcept>

#include "shr/registration/move_alternatives.h"
#include "shr/registration/registered_shape.h"
#include "shr/registration/state_descriptor.h"

namespace shr {

namespace {

// Fits and scores a hypothesis; invalid (score -inf) when too few points remain. The
// `projected` forms keep the hypothesis's projection for its τ.
class Scorer {
 public:
  Scorer(const RegistrationInput& in, const ScoreMaps& maps, const Trace& trace,
         const RefinementParams& p)
      : in_(in), maps_(maps), trace_(trace), params_(p) {}

  ScoredPose score(const Eigen::Matrix2Xf& sps) const {
    return score_hypothesis(in_.model, maps_, query(sps), params_.weights);
  }
  ScoredPose score(const Eigen::Matrix2Xf& sps, Hypothesis& projected) const {
    return score_hypothesis(in_.model, maps_, query(sps), params_.weights, projected);
  }

  // The hypothesis after SP `j` of `sps` takes action `a` (move_alternatives.h).
  ScoredPose score_move(const Eigen::Matrix2Xf& sps, int j, float step, Action a,
                        Hypothesis& projected) const {
    return shr::score_move(in_.model, maps_, {query(sps), j, step}, a, params_.weights, projected);
  }

  ScoredPose baseline(const std::array<bool, kNumFPs>& use) const {
    const std::vector<int> no_sps;
    const Eigen::Matrix2Xf none(2, 0);
    return score_hypothesis(in_.model, maps_, {no_sps, none, trace_.detected_fps, use, trace_.visible},
                            params_.weights);
  }

  // τ of a scored hypothesis, from the projection its score sampled.
  void state(const ScoredPose& h, const Hypothesis& projected, Eigen::VectorXf& tau) const {
    if (!h.valid) {
      tau.setZero(kStateSize);
    } else {
      state_descriptor(maps_, projected, trace_.visible, tau);
    }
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

// A hypothesis with too few visible points to fit, or degenerate ones, is answered by
// FP(All), and says so and why.
ScoredPose or_fp_all(const ScoredPose& p, const ScoredPose& fp_all) {
  if (p.valid) return p;
  ScoredPose f = fp_all;
  f.fallback = true;
  f.degenerate = p.degenerate;
  return f;
}

// The N · T1 · T2 moves of Algorithm 1, from the initial hypothesis. Each hypothesis is
// projected once (its score and its τ share the projection); the only allocations of a move
// are its record in the trace.
void run_moves(const RegistrationInput& in, Policy& policy, const RefinementParams& params,
               const Scorer& scorer, Trace& trace) {
  const float step = params.step_fraction * in.sample.omega();
  std::mt19937_64 rng(params.seed);
  Eigen::Matrix2Xf seed_positions = trace.init.positions, sps;
  const int n = static_cast<int>(params.sp_fps.size());
  trace.moves.reserve(static_cast<size_t>(params.iterations * params.steps * n));
  Hypothesis projected;                                 // the current hypothesis's landmarks
  std::array<Hypothesis, kNumActions> looked_at_projected;  // the look-aheads'
  for (int it = 0; it < params.iterations; ++it) {
    for (int j = 0; j < n; ++j) {
      sps = seed_positions;
      ScoredPose current = scorer.score(sps, projected);
      const float s0 = current.score.s;  // s^{j,0}
      policy.begin(j);
      for (int t = 1; t <= params.steps; ++t) {
        Move m;
        m.iteration = it, m.sp = j, m.step = t;
        scorer.state(current, projected, m.state);
        // What the policy looked ahead at is kept: the move it picks is not scored twice.
        std::array<std::optional<ScoredPose>, kNumActions> looked_at;
        const std::function<float(Action)> score_after = [&](Action a) {
          const int k = static_cast<int>(a);
          looked_at[k] = scorer.score_move(sps, j, step, a, looked_at_projected[k]);
          return looked_at[k]->score.s;
        };
        const PolicyDecision d = policy.decide({m.state, score_after}, rng);
        m.probabilities = d.probabilities;
        m.action = d.action;
        sps.col(j) += action_offset(d.action, step);
        if (const auto& seen = looked_at[static_cast<int>(d.action)]) {
          current = *seen;
          std::swap(projected, looked_at_projected[static_cast<int>(d.action)]);
        } else {
          current = scorer.score(sps, projected);
        }
        m.sp_positions = sps;
        m.pose = current.pose;
        m.score = current.score;
        m.reward = current.score.s - s0;
        m.skipped = !current.valid;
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

// The caller's blurred maps, when they are blurred as the parameters say.
const ScoreMaps& checked_maps(const ScoreMaps& maps, const RefinementParams& p) {
  if (maps.blur != p.blur)
    throw std::invalid_argument("refinement: the maps were blurred with sigma " +
                                std::to_string(maps.blur) + ", the parameters say " +
                                std::to_string(p.blur));
  return maps;
}

}  // namespace

ScoredPose score_hypothesis(const RegistrationModel& model, const ScoreMaps& maps,
                            const HypothesisQuery& q, const ScoreWeights& weights,
                            Hypothesis& projected) {
  ScoredPose r;
  try {
    r.pose = fit_hypothesis(model, q.sp_fps, q.sp_positions, q.detected, q.fit_with);
  } catch (const std::invalid_argument& e) {
    r.degenerate = dynamic_cast<const DegenerateFit*>(&e) != nullptr;
    r.score.s = -std::numeric_limits<float>::infinity();
    return r;
  }
  project_hypothesis(model, r.pose, projected);
  r.score = alignment_score(maps, projected, q.visible, weights);
  r.valid = true;
  return r;
}

ScoredPose score_hypothesis(const RegistrationModel& model, const ScoreMaps& maps,
                            const HypothesisQuery& q, const ScoreWeights& weights) {
  Hypothesis projected;
  return score_hypothesis(model, maps, q, weights, projected);
}

Trace refine(const RegistrationInput& in, Policy& policy, const RefinementParams& params) {
  validate(params);
  std::optional<ScoreMaps> own;
  const ScoreMaps& maps = in.maps ? checked_maps(*in.maps, params)
                                  : own.emplace(ScoreMaps::from(in.sample, params.blur));
  Trace trace;
  trace.sample_id = in.sample.id;
  trace.policy = policy.name();
  trace.sp_fps = params.sp_fps;
  trace.detected_fps = detected_fps(*in.sample.fp_maps, params.peak);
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
