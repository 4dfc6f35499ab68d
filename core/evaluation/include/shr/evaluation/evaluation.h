// Every figure of one registration against its sample's ground truth: what `shr register`'s
// tables, the viewer's plots, the dataset review and λ tuning show, computed in one place.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "shr/data/sample.h"
#include "shr/registration/hypothesis.h"
#include "shr/registration/trace.h"
#include "shr/registration/visibility.h"

namespace shr {

// One hypothesis: its score, and its errors over ω where the truth has a pose.
struct HypothesisFigures {
  bool valid = false;          // a pose could be fitted
  bool fallback = false;       // too few visible points: FP(All)'s figures stand in
  float s = 0;                 // the trace's score
  std::optional<float> nrme;   // the 38 landmarks (metrics.h), valid and with a true pose
  std::optional<float> nme;    // the 19 projected FPs, valid and with true FPs (a photo's too)
};

struct Evaluation {
  float occlusion = 0;  // the truth's occluders' share of the face ROI
  // The paper's baselines, SHR's initial hypothesis and its answer.
  HypothesisFigures fp_all, fp_vis, initial, best;
  std::vector<float> move_nrme;  // NRME after each move (NaN: skipped), with a true pose (else empty)
  std::optional<int> visibility_errors;  // decisions that disagree with the truth's visibility
  std::optional<OcclusionDecisions> visibility_decisions;  // the same, by kind
  // The paper's Table 2, with true FPs: each FP's error over ω of FP-net's detection and of
  // FP-net+SHR (the registered projection where an FP is judged occluded); empty otherwise.
  Eigen::VectorXf fp_net_errors, shr_errors;
  std::array<bool, kNumFPs> occluded{};  // FPs the truth says are hidden
};

// Throws std::invalid_argument when the trace and the sample do not match (point counts).
Evaluation evaluate(const Sample& sample, const RegistrationModel& model, const Trace& trace);

// The truth's occluders' share of the face ROI (0 without ground truth).
float occluded_fraction(const Sample& sample);

}  // namespace shr
