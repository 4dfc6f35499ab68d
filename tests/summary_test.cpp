#include "shr/evaluation/summary.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace shr {
namespace {

// A face whose FP-net errors are all `fp_net`, FP-net+SHR's all `shr`, with FP 0 occluded.
Evaluation face(float fp_net, float shr, std::optional<float> nrme_best = {}) {
  Evaluation e;
  e.fp_net_errors = Eigen::VectorXf::Constant(kNumFPs, fp_net);
  e.shr_errors = Eigen::VectorXf::Constant(kNumFPs, shr);
  e.occluded[0] = true;
  e.best.nrme = nrme_best;
  return e;
}

TEST(Summary, AveragesFacesCountsFailuresAndTheOccludedFPs) {
  std::vector<Evaluation> faces{face(0.02f, 0.01f, 0.03f), face(0.06f, 0.03f, 0.05f)};
  faces[1].fp_net_errors[0] = 0.25f;  // its occluded FP
  faces[1].best.fallback = true;
  const Summary s = summarise(faces);
  EXPECT_EQ(s.faces, 2);
  EXPECT_EQ(s.fallbacks, 1);
  EXPECT_NEAR(s.fp_net.nme, (0.02f + (18 * 0.06f + 0.25f) / 19) / 2, 1e-6f);
  EXPECT_NEAR(*s.fp_net.occluded_nme, (0.02f + 0.25f) / 2, 1e-6f);
  EXPECT_FLOAT_EQ(s.fp_net.failures, 0.5f) << "one face above 0.04";
  EXPECT_FLOAT_EQ(s.shr.failures, 0.0f);
  EXPECT_NEAR(*s.nrme_best, 0.04f, 1e-6f);
  EXPECT_FALSE(s.nrme_fp_all.has_value()) << "no truth pose: no NRME";
}

TEST(Summary, OfNothingIsEmptyAndMismatchedFlagsAreAnError) {
  EXPECT_EQ(summarise({}).faces, 0);
  EXPECT_EQ(test::error_message([] { summarise_landmarks({Eigen::VectorXf::Zero(kNumFPs)}, {}); }),
            "landmark summary: one set of occluded flags a face is needed");
}

}  // namespace
}  // namespace shr
