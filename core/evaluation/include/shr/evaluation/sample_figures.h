// What `shr register`'s dataset tables show of one sample: kept per sample so that the shards
// of a run (shard_result.h) merge into the tables one run prints.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "shr/evaluation/results.h"
#include "shr/registration/visibility.h"

namespace shr {

// The 19 FPs' errors over ω of one face (the paper's Table 2): FP-net's detections, FP-net+SHR
// with each policy, dlib's when asked (else empty); and which FPs the truth says are occluded.
// Where the networks' crop came from (Sample's box provenance), whether it was the true
// landmark box (--crop truth, an oracle), and whether dlib's own detector missed the face (then
// dlib has no errors: the face is not found for dlib).
struct LandmarkErrors {
  Eigen::VectorXf fp_net, dlib;
  Eigen::VectorXf dlib_on_detector;  // kDlibOnDetectorMethod's; empty where it did not run
  std::vector<Eigen::VectorXf> shr;
  std::array<bool, kNumFPs> occluded{};
  std::string box_from;
  bool crop_from_truth = false, dlib_missed = false;
  bool dlib_ran() const { return dlib.size() > 0 || dlib_missed; }
};

// Column c: FP(All), FP(Vis), then +SHR with each policy.
struct SampleFigures {
  float occlusion = 0;
  std::vector<float> score;
  std::vector<std::optional<float>> error;  // none: no ground truth
  bool fallback = false;  // too few FPs judged visible: FP(Vis) and +SHR are FP(All)
  // Each FP's decision against the truth's, where it has visibility.
  std::optional<std::array<OcclusionDecisions, kNumFPs>> visibility;
  std::optional<LandmarkErrors> landmarks;
  std::vector<ResultRow> results;  // results.h's rows of every method
};

}  // namespace shr
