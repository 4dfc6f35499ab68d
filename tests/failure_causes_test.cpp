// The cause tags of a registration, each on a sample and trace built to show it alone.
#include "shr/evaluation/failure_causes.h"

#include <gtest/gtest.h>

#include "short_registration.h"

namespace shr {
namespace {

// A synthetic face (16 % occluded) and a trace made right by hand: every hypothesis at the
// true pose, the visibility decisions the truth's, the SPs on their true FPs.
class FailureCauseTags : public test::ShortRegistration {
 protected:
  void SetUp() override {
    test::ShortRegistration::SetUp();
    if (IsSkipped()) return;
    trace_.fp_vis.pose = trace_.best.pose = sample_.truth->pose->camera;
    trace_.fp_vis.valid = trace_.best.valid = true;
    trace_.fp_vis.fallback = trace_.best.fallback = false;
    for (int k = 0; k < kNumFPs; ++k) trace_.visible[k] = sample_.truth->fp_visibility->visible(k);
    trace_.best_move = -1;
    for (size_t j = 0; j < trace_.sp_fps.size(); ++j)
      trace_.init.positions.col(static_cast<Eigen::Index>(j)) = sample_.truth->fps.col(trace_.sp_fps[j]);
  }

  FailureCauses causes(const FailureCauseSettings& settings = {}) const {
    return failure_causes(sample_, *model_, trace_, evaluate(sample_, *model_, trace_), settings);
  }
  static FailureCauses only(FailureCause c) { return FailureCauses().set(static_cast<size_t>(c)); }
};

TEST_F(FailureCauseTags, ARightRegistrationHasNone) {
  EXPECT_TRUE(causes().none()) << causes();
}

TEST_F(FailureCauseTags, OneWrongVisibilityDecisionIsAVisibilityError) {
  trace_.visible[4] = !trace_.visible[4];
  EXPECT_EQ(causes(), only(FailureCause::VisibilityError));
  FailureCauseSettings two;
  two.visibility_errors = 2;
  EXPECT_TRUE(causes(two).none()) << "one decision is below a threshold of two";
  sample_.truth->fp_visibility.reset();
  EXPECT_TRUE(causes().none()) << "without the truth's visibility, nothing to disagree with";
}

TEST_F(FailureCauseTags, AnSpBeyondTheFaceRoiByTheMarginLeftTheFace) {
  const float omega = sample_.omega();
  trace_.init.positions(0, 0) = sample_.roi.x - 0.05f * omega;  // inside the 0.1 ω margin
  EXPECT_TRUE(causes().none());
  trace_.init.positions(0, 0) = sample_.roi.x - 0.15f * omega;
  EXPECT_EQ(causes(), only(FailureCause::SpLeftFace));
  FailureCauseSettings wide;
  wide.sp_margin = 0.2f;
  EXPECT_TRUE(causes(wide).none());
  // The best move's SPs count, not where they started.
  trace_.best_move = 0;
  trace_.moves[0].sp_positions = trace_.init.positions;
  trace_.moves[0].sp_positions(1, 1) = sample_.roi.y + sample_.roi.height + 0.3f * omega;
  trace_.init.positions(0, 0) = sample_.roi.x;
  EXPECT_EQ(causes(), only(FailureCause::SpLeftFace));
}

// The true contour moved out by 0.1 ω: the registration's contour is 0.1 ω off while its
// inner FPs are right; moving the whole face by 0.06 ω as well leaves a ratio under 2.
TEST_F(FailureCauseTags, AContourFarWorseThanTheInnerFaceIsMisaligned) {
  const float omega = sample_.omega();
  const float centre = sample_.truth->fps.row(0).mean();
  for (int k = 0; k < kNumNFPs; ++k) {
    if (nfp_layout()[static_cast<size_t>(k)].kind != NfpKind::Contour) continue;
    const float side = sample_.truth->nfps(0, k) < centre ? -1.0f : 1.0f;
    sample_.truth->nfps(0, k) += side * 0.1f * omega;
  }
  EXPECT_EQ(causes(), only(FailureCause::ContourMisaligned));
  FailureCauseSettings lenient;
  lenient.contour_error = 0.12f;
  EXPECT_TRUE(causes(lenient).none()) << "0.1 ω is under a 0.12 ω floor";
  sample_.truth->fps.row(1).array() += 0.06f * omega;
  sample_.truth->nfps.row(1).array() += 0.06f * omega;
  EXPECT_FALSE(causes()[static_cast<size_t>(FailureCause::ContourMisaligned)])
      << "the contour (about 0.12 ω) is not twice as wrong as the inner FPs (0.06 ω)";
}

TEST_F(FailureCauseTags, AFallbackOrAnInvalidPoseIsNoPoseFitted) {
  trace_.best.fallback = true;
  EXPECT_EQ(causes(), only(FailureCause::NoPoseFitted));
  trace_.best.fallback = false;
  trace_.fp_vis.valid = false;
  EXPECT_EQ(causes(), only(FailureCause::NoPoseFitted));
}

TEST_F(FailureCauseTags, AFaceMarkedNotFoundIsNoFaceFound) {
  sample_.provenance = R"({"box_from": "detected"})";
  EXPECT_TRUE(causes().none());
  sample_.provenance = std::string(R"({"box_from": ")") + kNoDetection + "\"}";
  EXPECT_EQ(causes(), only(FailureCause::NoFaceFound));
}

TEST_F(FailureCauseTags, AMismatchedTraceIsRefused) {
  trace_.init.positions = Eigen::Matrix2Xf::Zero(2, 1);
  EXPECT_NE(test::error_message([&] { causes(); }).find("failure causes: the trace of " + sample_.id),
            std::string::npos);
}

TEST(FailureCauseNames, EachCauseHasANameAndAKey) {
  EXPECT_STREQ(failure_cause_name(FailureCause::SpLeftFace), "SP left the face");
  EXPECT_STREQ(failure_cause_key(FailureCause::NoFaceFound), "no_face");
  for (int c = 0; c < kFailureCauses; ++c) EXPECT_GT(std::string(failure_cause_key(static_cast<FailureCause>(c))).size(), 0u);
}

}  // namespace
}  // namespace shr
