#include "shr/evaluation/failure_causes.h"

#include <stdexcept>

namespace shr {

namespace {

constexpr const char* kNames[kFailureCauses] = {"visibility error", "SP left the face",
                                                "contour misaligned", "no pose fitted",
                                                "no face found"};
constexpr const char* kKeys[kFailureCauses] = {"visibility", "sp_left_face", "contour",
                                               "no_pose", "no_face"};

bool sp_left_face(const Sample& s, const Trace& t, float margin) {
  const float m = margin * s.omega();
  const cv::Rect2f& r = s.roi;
  const Eigen::Matrix2Xf& sps = best_sp_positions(t);
  for (Eigen::Index j = 0; j < sps.cols(); ++j) {
    const float x = sps(0, j), y = sps(1, j);
    if (x < r.x - m || x > r.x + r.width + m || y < r.y - m || y > r.y + r.height + m) return true;
  }
  return false;
}

bool contour_misaligned(const Sample& s, const RegistrationModel& model, const Trace& t,
                        const FailureCauseSettings& settings) {
  if (!s.truth || !t.best.valid) return false;
  const Hypothesis h = project_hypothesis(model, t.best.pose);
  const Eigen::VectorXf fp = point_errors(h.fps, s.truth->fps, s.omega());
  const Eigen::VectorXf nfp = point_errors(h.nfps, s.truth->nfps, s.omega());
  double contour = 0;
  int contour_count = 0;
  for (int k = 0; k < kNumNFPs; ++k) {
    if (nfp_layout()[static_cast<size_t>(k)].kind == NfpKind::Contour) contour += nfp[k], ++contour_count;
  }
  const double inner = (fp.sum() - fp[kChinFp]) / (kNumFPs - 1);
  const double c = contour / contour_count;
  return c > settings.contour_error && c > settings.contour_ratio * inner;
}

bool no_pose_fitted(const Trace& t) {
  return !t.fp_vis.valid || t.fp_vis.fallback || !t.best.valid || t.best.fallback;
}

}  // namespace

const char* failure_cause_name(FailureCause c) { return kNames[static_cast<int>(c)]; }
const char* failure_cause_key(FailureCause c) { return kKeys[static_cast<int>(c)]; }

FailureCauses failure_causes(const Sample& s, const RegistrationModel& model, const Trace& t,
                             const Evaluation& e, const FailureCauseSettings& settings) {
  if (t.detected_fps.cols() != kNumFPs || best_sp_positions(t).cols() != static_cast<Eigen::Index>(t.sp_fps.size()))
    throw std::invalid_argument("failure causes: the trace of " + s.id + " has not 19 FPs and one position an SP");
  FailureCauses causes;
  const auto set = [&](FailureCause c, bool on) { causes.set(static_cast<size_t>(c), on); };
  set(FailureCause::VisibilityError, e.visibility_errors && *e.visibility_errors >= settings.visibility_errors);
  set(FailureCause::SpLeftFace, sp_left_face(s, t, settings.sp_margin));
  set(FailureCause::ContourMisaligned, contour_misaligned(s, model, t, settings));
  set(FailureCause::NoPoseFitted, no_pose_fitted(t));
  set(FailureCause::NoFaceFound, box_from(s) == kNoDetection);
  return causes;
}

}  // namespace shr
