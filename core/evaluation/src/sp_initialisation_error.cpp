#include "shr/evaluation/sp_initialisation_error.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "shr/evaluation/metrics.h"
#include "shr/registration/sensible_points.h"

namespace shr {

namespace {

// The SPs' positions (2 x N) against the true FPs they stand for, over ω.
float sp_nme(const Eigen::Matrix2Xf& positions, const Sample& s, const std::vector<int>& sp_fps) {
  Eigen::Matrix2Xf truth(2, positions.cols());
  for (size_t j = 0; j < sp_fps.size(); ++j) truth.col(static_cast<Eigen::Index>(j)) = s.truth->fps.col(sp_fps[j]);
  return nme(positions, truth, s.omega());
}

}  // namespace

SpInitialisationErrors sp_initialisation_errors(const RegistrationInput& in, const Trace& t,
                                                const RefinementParams& params) {
  const Sample& s = in.sample;
  if (!s.truth) throw std::invalid_argument(s.id + ": SP initialisation error needs the true FPs");
  const std::vector<int>& sp = params.sp_fps;
  if (t.sp_fps != sp || t.init.positions.cols() != static_cast<Eigen::Index>(sp.size()))
    throw std::invalid_argument(s.id + ": the trace's SPs are not the refinement's");
  const RetrievalFeature feature =
      in.feature || !in.references ? in.feature : retrieval_feature(in.references->feature);
  const auto initialise = [&](float retrieval_yaw) {
    return initialise_sps({in.model, t.detected_fps, t.visible, sp, s, in.references, retrieval_yaw, feature});
  };
  SpInitialisationErrors e;
  const SpInitialisation reprojected = initialise(std::numeric_limits<float>::infinity());
  e.reprojection = sp_nme(reprojected.positions, s, sp);
  if (in.references) {
    // Beyond any yaw below zero: retrieval wherever it can run at all.
    const SpInitialisation retrieved = initialise(-1);
    if (retrieved.method == "retrieval") e.retrieval = sp_nme(retrieved.positions, s, sp);
  }
  e.rule = sp_nme(t.init.positions, s, sp);
  Eigen::Matrix2Xf detected(2, static_cast<Eigen::Index>(sp.size()));
  for (size_t j = 0; j < sp.size(); ++j) detected.col(static_cast<Eigen::Index>(j)) = t.detected_fps.col(sp[j]);
  e.fp_net = sp_nme(detected, s, sp);
  return e;
}

}  // namespace shr
