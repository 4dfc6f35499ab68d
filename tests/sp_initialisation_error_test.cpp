#include "shr/evaluation/sp_initialisation_error.h"

#include <gtest/gtest.h>

#include "short_registration.h"
#include "shr/registration/sensible_points.h"

namespace shr {
namespace {

// The sample's own shape, exact detections of every FP and a reference database of the
// sample's true shape: every way of placing the SPs finds them.
class SpInitialisationError : public test::ShortRegistration {
 protected:
  void SetUp() override {
    test::ShortRegistration::SetUp();
    if (IsSkipped()) return;
    trace_.detected_fps = sample_.truth->fps;
    trace_.visible.fill(true);
    trace_.init.positions = Eigen::Matrix2Xf(2, 3);
    for (int j = 0; j < 3; ++j) trace_.init.positions.col(j) = sample_.truth->fps.col(params_.sp_fps[j]);
    for (int i = 0; i < kRetrievedShapes; ++i) {
      references_.features.push_back(Eigen::VectorXf::Constant(4, static_cast<float>(i)));
      references_.shapes.push_back(sample_.truth->fps);
    }
    references_.feature = "custom";
  }
  SpInitialisationErrors errors() {
    const RetrievalFeature feature = [](const Sample&) { return Eigen::VectorXf::Zero(4).eval(); };
    return sp_initialisation_errors({sample_, *model_, setup_.visibility_for(sample_), &references_, feature},
                                    trace_, params_);
  }
  RefinementParams params_;
  ReferenceDatabase references_;
};

TEST_F(SpInitialisationError, ExactDetectionsAndExactReferencesStartTheSpsOnTheirFps) {
  const SpInitialisationErrors e = errors();
  EXPECT_NEAR(e.fp_net, 0, 1e-6);
  EXPECT_NEAR(e.rule, 0, 1e-6);
  ASSERT_TRUE(e.retrieval);
  EXPECT_LT(*e.retrieval, 1e-4);      // the similarity alignment of the truth onto itself
  EXPECT_LT(e.reprojection, 0.01);    // the weak-perspective fit of the sample's own shape
}

TEST_F(SpInitialisationError, AnSpDetectedOffItsFpIsFoundByReprojectionAndRetrieval) {
  // The three SP FPs detected 0.1 ω to the right, and judged occluded: FP-net is 0.1 ω off,
  // the pose of the 16 others and the reference shape aligned to them are not.
  for (int f : params_.sp_fps) {
    trace_.detected_fps(0, f) += 0.1f * sample_.omega();
    trace_.visible[f] = false;
  }
  const SpInitialisationErrors e = errors();
  EXPECT_NEAR(e.fp_net, 0.1f, 1e-4);
  EXPECT_LT(e.reprojection, 0.02f);
  ASSERT_TRUE(e.retrieval);
  EXPECT_LT(*e.retrieval, 1e-4);
}

TEST_F(SpInitialisationError, WithoutReferencesThereIsNoRetrievalAndWithoutTruthNoError) {
  const SpInitialisationErrors e =
      sp_initialisation_errors({sample_, *model_, setup_.visibility_for(sample_), nullptr}, trace_, params_);
  EXPECT_FALSE(e.retrieval);
  Sample no_truth = sample_;
  no_truth.truth.reset();
  EXPECT_THROW(sp_initialisation_errors({no_truth, *model_, setup_.visibility_for(sample_), nullptr}, trace_, params_),
               std::invalid_argument);
  RefinementParams other = params_;
  other.sp_fps = {1, 2};
  EXPECT_THROW(sp_initialisation_errors({sample_, *model_, setup_.visibility_for(sample_), nullptr}, trace_, other),
               std::invalid_argument);
}

}  // namespace
}  // namespace shr
