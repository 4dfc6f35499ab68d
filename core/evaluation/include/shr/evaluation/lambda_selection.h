// Choosing the weights λ of the alignment score (Section 5, "Parameter selection").
//
// For each image the inference protocol is run and every hypothesis's s1, s2, s3 and NRME
// are kept. Stage 1 (λ2 = 0): the λ1 in [0:0.01:1] whose score λ1 s1 + (1 - λ1) s3 orders the
// image's hypotheses best by NRME under NDCG; the mean over images gives λ1* : λ3*. Stage 2:
// with that ratio fixed, the same search over a in [0:0.01:1] for a (λ1* s1 + λ3* s3) +
// (1 - a) s2 gives (λ1 + λ3) : λ2; λ1 + λ2 + λ3 = 1 gives each weight.
//
// Choices where the paper is silent (documented and tested):
//   - relevance of a hypothesis for NDCG: (worst NRME - its NRME) / (worst - best) within its
//     image, so the best hypothesis has gain 1 and the worst 0; DCG = Σ gain / log2(rank + 1)
//     over the whole list;
//   - ties in the line search: the mean of all grid values that reach the maximum (a flat
//     stretch gives its middle, not its edge);
//   - images whose hypotheses all have the same NRME carry no ordering and are skipped.
#pragma once

#include <vector>

namespace shr {

struct HypothesisRecord {
  float s1 = 0, s2 = 0, s3 = 0;
  float nrme = 0;
};
using ImageHypotheses = std::vector<HypothesisRecord>;

// NDCG in [0, 1] of ordering by `score` (highest first) against relevance from `nrme`.
// Returns -1 when the NRMEs are all equal (no ordering to learn).
double ndcg(const std::vector<float>& score, const std::vector<float>& nrme);

// The t in [0:step:1] whose score t·a + (1 - t)·b has the best NDCG (ties: their mean), or
// -1 when the image carries no ordering.
float best_mix(const std::vector<float>& a, const std::vector<float>& b,
               const std::vector<float>& nrme, float step = 0.01f);

struct LambdaSelection {
  float lambda1 = 0, lambda2 = 0, lambda3 = 0;
  float stage1_lambda1 = 0;  // the mean λ1* of stage 1 (λ3* = 1 - λ1*)
  float stage2_share = 0;    // the mean a of stage 2: λ1 + λ3
  int stage1_images = 0, stage2_images = 0;  // images that carried an ordering
};

// Stage 1 on `first` (the paper: the validation set), stage 2 on `second` (the paper: the
// training set). Throws std::invalid_argument when a stage has no image with an ordering.
LambdaSelection select_lambda(const std::vector<ImageHypotheses>& first,
                              const std::vector<ImageHypotheses>& second, float step = 0.01f);

// The mean NDCG over images of ordering by λ1 s1 + λ2 s2 + λ3 s3.
double mean_ndcg(const std::vector<ImageHypotheses>& images, float lambda1, float lambda2,
                 float lambda3);

}  // namespace shr
