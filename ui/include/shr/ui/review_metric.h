// What the dataset table judges a failure by (review.h): a row's metric against a threshold,
// above it for errors and their changes, below it for scores.
#pragma once

namespace shr::ui {

// Numbered as sessions save them: new metrics go at the end.
enum class ReviewMetric : int {
  NrmeBest, NrmeFpVis, ScoreBest, VisibilityErrors,
  NmeShr, NmeFpNet, NmeDlib,    // the paper's Table 2 landmarks (FP-net+SHR, FP-net, dlib)
  DeltaNme, DeltaNrme, DeltaS,  // what SHR changed against FP(Vis)
};
inline constexpr int kReviewMetrics = 10;

const char* review_metric_name(ReviewMetric m);  // "NME (FP-net+SHR) above", ...
bool fails_below(ReviewMetric m);                // the scores: s, Δs
// Where a metric starts when chosen: the paper's failure NME for the landmarks, 0.02 for NRME
// (a visibly wrong mesh), 0.3 for s, 0 for the changes (SHR made it worse) and the visibility
// errors (any).
float default_threshold(ReviewMetric m);

}  // namespace shr::ui
