// Why a registration may have failed: tags an annotator filters the dataset table by, each
// a plain test on what core recorded (the trace, its evaluation against the truth).
//
//   visibility error    at least `visibility_errors` FPs judged visible where the truth says
//                       occluded, or the other way round (needs the truth's visibility);
//   SP left the face    an SP of the best hypothesis lies outside the face ROI (the box of the
//                       true landmarks; of a photo, its landmark box) grown by `sp_margin` ω
//                       on every side;
//   contour misaligned  the best hypothesis's projected contour NFPs (Θ1's) are, on average,
//                       more than `contour_ratio` times as far from the truth as its inner FPs
//                       (every FP but the chin, which is on the contour), and further than
//                       `contour_error` ω (needs true landmarks);
//   no pose fitted      FP(Vis) or the best hypothesis could not be fitted, or fell back to
//                       FP(All) (fewer than 4 FPs judged visible);
//   no face found       the face detector found no face: the entry is marked not found
//                       (box_from, sample.h), or it did not load for that (NoFaceFound,
//                       face_detection.h).
#pragma once

#include <bitset>

#include "shr/data/sample.h"
#include "shr/evaluation/evaluation.h"
#include "shr/evaluation/metrics.h"
#include "shr/registration/hypothesis.h"
#include "shr/registration/trace.h"

namespace shr {

enum class FailureCause : int { VisibilityError, SpLeftFace, ContourMisaligned, NoPoseFitted, NoFaceFound };
inline constexpr int kFailureCauses = 5;
using FailureCauses = std::bitset<kFailureCauses>;

// "visibility error", "SP left the face", ... (the table's filter); and a CSV word each
// ("visibility", "sp_left_face", ...).
const char* failure_cause_name(FailureCause c);
const char* failure_cause_key(FailureCause c);

struct FailureCauseSettings {
  // One wrong decision already puts a hidden FP's detection (or a visible one's projection)
  // into x_h: it is a cause by itself.
  int visibility_errors = 1;
  // SPs start on FP-net's detections, all inside the landmark box; 0.1 ω (about an eye's
  // width) beyond it, an SP stands on no facial feature any more.
  float sp_margin = 0.1f;
  // Twice the inner face's error: the pose explains the eyes, nose and mouth but not the
  // outline (a wrong yaw or face width); below the paper's failure NME the outline is not
  // called misaligned, however it compares.
  float contour_ratio = 2.0f;
  float contour_error = kFailureNme;
};

// The causes a registration shows (all but NoFaceFound's load failure, which never reaches a
// trace). Throws std::invalid_argument when the trace and the sample do not match.
FailureCauses failure_causes(const Sample& sample, const RegistrationModel& model,
                             const Trace& trace, const Evaluation& evaluation,
                             const FailureCauseSettings& settings = {});

}  // namespace shr
