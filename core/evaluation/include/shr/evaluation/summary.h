// The figures of many registrations at once: what a table's row shows (the paper's Table 2
// for landmarks, Fig. 7 for NRME), from their evaluations.
#pragma once

#include <optional>
#include <vector>

#include "shr/evaluation/evaluation.h"

namespace shr {

// One method's 19 FPs on a set of faces: the mean of each face's NME, the mean error of the
// FPs the truth says are occluded (none when no FP is), and the share of faces whose NME is
// above kFailureNme.
struct LandmarkSummary {
  float nme = 0;
  std::optional<float> occluded_nme;
  float failures = 0;
};

struct Summary {
  int faces = 0;
  int fallbacks = 0;  // faces where FP(Vis) or +SHR fell back to FP(All)
  LandmarkSummary fp_net, shr;  // zero without true FPs
  // Where the truth has a pose: the mean NRME of FP(All), FP(Vis) and +SHR.
  std::optional<float> nrme_fp_all, nrme_fp_vis, nrme_best;
};

// The landmark figures of per-FP errors over ω (one vector of 19 a face) with the truth's
// occluded flags.
LandmarkSummary summarise_landmarks(const std::vector<Eigen::VectorXf>& errors,
                                    const std::vector<std::array<bool, kNumFPs>>& occluded);

Summary summarise(const std::vector<Evaluation>& evaluations);

// The failure rate over all the faces of a level, a face the face detector did not find being
// a failure: `failures` is the share of the `found` faces that failed.
float failures_over_all_faces(float failures, int found, int not_found);

}  // namespace shr
