// Registration results as rows a spreadsheet, a plotting script or `shr report` reads: one row
// per sample and method, written as CSV and JSON (`shr register --csv/--json`, the report's
// per-sample files) and read back.
//
// The methods: the pose hypotheses FP(All), FP(Vis) and "FP(Vis)+SHR POLICY" (score s, s1-s3,
// NRME where the truth has a pose, the NME of their projected 19 FPs, the pose, the time of
// the registration); the landmark methods of the paper's Table 2, "FP-net", "FP-net+SHR
// POLICY" (FP-net's detections where an FP is judged visible, the registered model's
// projection where occluded) and "dlib" (NME of the 19 FPs, the occluded FPs' mean error,
// failure = NME above 0.04).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shr/evaluation/evaluation.h"

namespace shr {

inline constexpr const char* kFpAllMethod = "FP(All)";
inline constexpr const char* kFpVisMethod = "FP(Vis)";
inline constexpr const char* kFpNetMethod = "FP-net";
inline constexpr const char* kDlibMethod = "dlib";
// dlib's predictor on the box the networks' face detector gave (moved into dlib's box
// convention): the two landmark predictors on the same faces.
inline constexpr const char* kDlibOnDetectorMethod = "dlib on the face detector's box";
// "FP(Vis)+SHR network", "FP-net+SHR greedy", ...
std::string shr_method(const std::string& policy);
std::string fp_net_shr_method(const std::string& policy);

struct ResultRow {
  std::string id;
  float occlusion = 0;  // the truth's occluded share of the face ROI
  std::string method;
  std::optional<float> s, s1, s2, s3;  // pose hypotheses
  std::optional<float> nrme;           // a pose hypothesis, with a true pose
  std::optional<float> nme;            // the 19 FPs, with true FPs
  std::optional<float> occluded_nme;   // the mean error of the FPs the truth says are occluded
  int occluded_fps = 0;                // how many (occluded_nme is their mean)
  std::optional<bool> failure;         // landmark methods: nme above kFailureNme
  std::optional<float> yaw, pitch, roll;    // a pose hypothesis's, in degrees
  std::optional<int> visibility_errors;     // FP(Vis) and +SHR: decisions against the truth's
  std::optional<float> time_ms;             // +SHR: the registration's time
  bool fallback = false;  // fewer than 4 FPs judged visible: FP(All)'s pose stands in
};

// The occlusion level a row belongs to, in whole percent (the paper's 1, 4, 9, 16, 25 %).
int occlusion_percent(float occlusion);

// A sample registered by one policy: FP(All) and FP(Vis) (and FP-net, with true FPs) when
// `with_baselines` (the first policy of several), then FP(Vis)+SHR and FP-net+SHR.
std::vector<ResultRow> result_rows(const Sample& sample, const Trace& trace,
                                   const Evaluation& evaluation, const std::string& policy,
                                   bool with_baselines, std::optional<float> time_ms = {});

// A landmark method's row from each FP's error over ω and the truth's occluded flags.
ResultRow landmark_row(const std::string& id, float occlusion, const std::string& method,
                       const Eigen::VectorXf& errors, const std::array<bool, kNumFPs>& occluded);

// The CSV (a header, then a row each; absent values empty) and its reader, which throws
// std::runtime_error naming `what` and the line for a missing column or a malformed value.
std::string results_csv(const std::vector<ResultRow>& rows);
std::vector<ResultRow> parse_results_csv(const std::string& text, const std::string& what);

// What produced a set of results, recorded beside them: the tool's version, the data, the
// seeds, the settings, as names and values in the order given.
using Metadata = std::vector<std::pair<std::string, std::string>>;

// {"format": "shr-results", "version": 1, "metadata": {...}, "summary": [...], "rows": [...]}:
// the summary has, per method and occlusion level (and "all"), the count, the mean and
// spread (box_statistics) of s, NRME and NME, the occluded FPs' pooled mean error and the
// failure rate.
std::string results_json(const std::vector<ResultRow>& rows, const Metadata& metadata);

}  // namespace shr
