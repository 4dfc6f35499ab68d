// The paper's Section 5 as report sections (report_section.h), from registration results
// (results.h) and SP initialisation errors:
//   Fig. 5   the SPs' initialisation error (NME of the N SPs) by occlusion level: robust
//            retrieval, reprojection, SHR's rule (by the head's yaw), FP-net's prediction;
//   Fig. 6   the alignment score s of FP(Vis) and of FP(Vis)+SHR with each policy (greedy,
//            the networks, random): per sample (sorted by FP(Vis)'s s, as the paper draws
//            it) and as boxplots by occlusion level;
//   Fig. 7   NRME of FP(All), FP(Vis) and FP(Vis)+SHR by occlusion level (samples with a true
//            pose: synthetic, or photos reconstructed by `shr reconstruct`);
//   Table 2  the 19 FPs' NME, the occluded FPs' NME and the failure rate (NME > 4 %) of
//            FP-net, FP-net+SHR and dlib by level, with the paper's values (COFW) beside;
//   learning curves of `train-policy` and `train-detector` (their training.csv).
// A section is empty (no rows) when the results hold nothing it can show (has_content).
#pragma once

#include <map>

#include <string>
#include <vector>

#include "shr/common/csv.h"
#include "shr/evaluation/results.h"
#include "shr/evaluation/sp_initialisation_error.h"
#include "shr/report/report_section.h"

namespace shr {

struct SpInitialisationRow {
  std::string id;
  float occlusion = 0;
  SpInitialisationErrors errors;
};

// The paper's Table 2 (NME, occluded NME, failure rate in %, on COFW).
struct PaperTable2Row {
  const char* method;
  float nme, occluded_nme, failures;
};
inline constexpr PaperTable2Row kPaperTable2[] = {
    {"RCPR", 3.15f, 4.50f, 18.15f}, {"FP-Net", 2.41f, 4.22f, 4.73f}, {"FP-Net+SHR", 2.36f, 3.97f, 2.96f}};

ReportSection fig5_section(const std::vector<SpInitialisationRow>& rows);
// `policies`: those registered, in the results' order ("network", "greedy", "random").
ReportSection fig6_section(const std::vector<ResultRow>& rows, const std::vector<std::string>& policies);
// `policy`: whose FP(Vis)+SHR (and FP-net+SHR) the figure and table show.
ReportSection fig7_section(const std::vector<ResultRow>& rows, const std::string& policy);
// The faces a landmark method did not find (its face detector missed them), by method and
// occlusion level in whole percent: Table 2 counts them and their failures over all faces.
using NotFound = std::map<std::string, std::map<int, int>>;
ReportSection table2_section(const std::vector<ResultRow>& rows, const std::string& policy,
                             const NotFound& not_found = {});
// A training log: `epoch` against each other column but `seconds`, train_X and validation_X
// on one plot. Throws std::runtime_error naming `name` when it has no epoch column or a value
// is not a number.
ReportSection learning_curve_section(const CsvTable& log, const std::string& name);

bool has_content(const ReportSection& section);

}  // namespace shr
