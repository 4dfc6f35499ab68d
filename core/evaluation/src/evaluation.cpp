#include "shr/evaluation/evaluation.h"

#include <algorithm>
#include <limits>

#include "shr/evaluation/metrics.h"
#include "shr/evaluation/registration_result.h"

namespace shr {

namespace {

HypothesisFigures figures(const Sample& s, const RegistrationModel& model, const ScoredPose& p) {
  HypothesisFigures f;
  f.valid = p.valid;
  f.fallback = p.fallback;
  f.s = p.score.s;
  if (!p.valid || !s.truth) return f;
  f.nme = nme(p.pose.project(model.fps), s.truth->fps, s.omega());
  if (s.truth->pose) f.nrme = nrme(model, p.pose, *s.truth, s.omega());
  return f;
}

}  // namespace

float occluded_fraction(const Sample& s) {
  if (!s.truth) return 0;
  float a = 0;
  for (const Occluder& o : s.truth->occluders) a += o.rect.area();
  return a / std::max(1.0f, s.roi.area());
}

Evaluation evaluate(const Sample& s, const RegistrationModel& model, const Trace& t) {
  Evaluation e;
  e.occlusion = occluded_fraction(s);
  e.fp_all = figures(s, model, t.fp_all);
  e.fp_vis = figures(s, model, t.fp_vis);
  e.initial = figures(s, model, t.initial);
  e.best = figures(s, model, t.best);
  if (!s.truth) return e;
  const GroundTruth& truth = *s.truth;
  if (truth.pose) {
    e.move_nrme.reserve(t.moves.size());
    for (const Move& m : t.moves)  // a skipped move has no pose
      e.move_nrme.push_back(m.skipped ? std::numeric_limits<float>::quiet_NaN() : nrme(model, m.pose, truth, s.omega()));
  }
  if (truth.fp_visibility) {
    OcclusionDecisions& d = e.visibility_decisions.emplace();
    for (int k = 0; k < kNumFPs; ++k) {
      e.occluded[k] = !truth.fp_visibility->visible(k);
      d.add(!t.visible[k], e.occluded[k]);
    }
    e.visibility_errors = d.errors();
  }
  e.fp_net_errors = point_errors(t.detected_fps, truth.fps, s.omega());
  e.shr_errors = point_errors(fp_net_shr_landmarks(model, t), truth.fps, s.omega());
  return e;
}

}  // namespace shr
