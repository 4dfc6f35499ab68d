// The paper's Fig. 5: how far the SensiblePoints start from where they belong, the NME of the
// N SPs against the true FPs they stand for, by each way of placing them:
//   retrieval     the median of the 5 nearest reference shapes, each aligned to x_v
//                 (Section 3.3's robust shape retrieval, whatever the head's yaw);
//   reprojection  the head pose fitted to x_v, reprojecting the SPs' FPs;
//   SHR's rule    what the refinement starts from: reprojection up to 30° of yaw, retrieval
//                 beyond (the trace's x_c^0);
//   FP-net        FP-net's own prediction of those FPs (x_a), the paper's comparison.
#pragma once

#include <optional>

#include "shr/registration/refinement.h"
#include "shr/registration/trace.h"

namespace shr {

struct SpInitialisationErrors {
  std::optional<float> retrieval;  // none without references or with fewer than 2 FPs visible
  float reprojection = 0, rule = 0, fp_net = 0;
};

// From the inputs and the trace of one registration (its x_a, visibility and x_c^0) with the
// refinement's SPs and retrieval settings. Throws std::invalid_argument for a sample without
// true FPs, or a trace whose SPs do not match `params`.
SpInitialisationErrors sp_initialisation_errors(const RegistrationInput& in, const Trace& trace,
                                                const RefinementParams& params);

}  // namespace shr
