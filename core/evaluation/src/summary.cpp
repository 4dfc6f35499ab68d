#include "shr/evaluation/summary.h"

#include <stdexcept>

#include "shr/evaluation/metrics.h"

namespace shr {

namespace {

// The mean of the values present, or none.
struct Mean {
  double sum = 0;
  int count = 0;
  void add(const std::optional<float>& v) {
    if (v) sum += *v, ++count;
  }
  std::optional<float> value() const {
    if (!count) return std::nullopt;
    return static_cast<float>(sum / count);
  }
};

}  // namespace

LandmarkSummary summarise_landmarks(const std::vector<Eigen::VectorXf>& errors,
                                    const std::vector<std::array<bool, kNumFPs>>& occluded) {
  if (errors.size() != occluded.size())
    throw std::invalid_argument("landmark summary: one set of occluded flags a face is needed");
  LandmarkSummary r;
  if (errors.empty()) return r;
  double all = 0;
  Mean hidden;
  std::vector<float> per_face;
  for (size_t i = 0; i < errors.size(); ++i) {
    if (errors[i].size() != kNumFPs)
      throw std::invalid_argument("landmark summary: a face has not 19 FP errors");
    per_face.push_back(errors[i].mean());
    all += per_face.back();
    for (int k = 0; k < kNumFPs; ++k)
      if (occluded[i][k]) hidden.add(errors[i][k]);
  }
  r.nme = static_cast<float>(all / errors.size());
  r.occluded_nme = hidden.value();
  r.failures = failure_rate(per_face, kFailureNme);
  return r;
}

Summary summarise(const std::vector<Evaluation>& evaluations) {
  Summary r;
  r.faces = static_cast<int>(evaluations.size());
  if (evaluations.empty()) return r;
  std::vector<Eigen::VectorXf> fp_net, shr;
  std::vector<std::array<bool, kNumFPs>> occluded;
  Mean nrme_all, nrme_vis, nrme_best;
  for (const Evaluation& e : evaluations) {
    nrme_all.add(e.fp_all.nrme), nrme_vis.add(e.fp_vis.nrme), nrme_best.add(e.best.nrme);
    r.fallbacks += e.fp_vis.fallback || e.best.fallback;
    if (e.fp_net_errors.size())
      fp_net.push_back(e.fp_net_errors), shr.push_back(e.shr_errors), occluded.push_back(e.occluded);
  }
  r.nrme_fp_all = nrme_all.value(), r.nrme_fp_vis = nrme_vis.value(), r.nrme_best = nrme_best.value();
  r.fp_net = summarise_landmarks(fp_net, occluded);
  r.shr = summarise_landmarks(shr, occluded);
  return r;
}

float failures_over_all_faces(float failures, int found, int not_found) {
  const int all = found + not_found;
  return all ? (failures * static_cast<float>(found) + static_cast<float>(not_found)) / static_cast<float>(all) : 0.0f;
}

}  // namespace shr
