#include "shr/registration/sensible_points.h"

#include <gtest/gtest.h>

#include "shr/registration/refinement.h"
#include "synthetic_faces.h"

namespace shr {
namespace {

using SensiblePointsOnFaces = test::SyntheticFaces;

TEST_F(SensiblePointsOnFaces, TurnedFacesInitialiseSpsByRetrieval) {
  std::vector<Sample> refs;
  for (int i = 0; i < 30; ++i) refs.push_back(sample(6, i));
  const ReferenceDatabase db = build_reference_database(refs);
  EXPECT_EQ(db.size(), 30);
  SynthConfig c;
  c.pose.fixed = Eigen::Vector3f(60, 0, 0);
  c.occlusion_levels = {0.0f};
  const Sample s = synthesize(*model_, "default", c, 7, 0);
  const RegistrationModel m = registration_model(s);
  GreedyPolicy greedy;
  RefinementParams p;
  p.iterations = 1;
  const Trace t = refine({s, m, visibility_, &db}, greedy, p);
  EXPECT_EQ(t.init.method, "retrieval");
  EXPECT_EQ(t.init.retrieved.size(), 5u);
  EXPECT_GT(std::abs(t.init.yaw), 30.0f);
  // The feature is pluggable: retrieval asks the one it is given.
  int calls = 0;
  const RetrievalFeature counting = [&](const Sample& x) {
    ++calls;
    return map_window_feature(x);
  };
  const ReferenceDatabase counted = build_reference_database(refs, counting);
  EXPECT_EQ(calls, 30);
  refine({s, m, visibility_, &counted, counting}, greedy, p);
  EXPECT_EQ(calls, 31);
  // The database round trips.
  const auto dir = test::scratch_dir();
  save_reference_database(db, (dir / "refs.json").string());
  const ReferenceDatabase back = load_reference_database((dir / "refs.json").string());
  EXPECT_EQ(back.size(), 30);
  EXPECT_EQ(back.feature, "map-window");
  EXPECT_LT((back.features[4] - db.features[4]).cwiseAbs().maxCoeff(), 0.5e-4f + 1e-6f) << "four decimals";
  EXPECT_NE(test::error_message([&] { save_reference_database(counted, (dir / "c.json").string()); })
                .find("a database of a custom feature cannot be saved"),
            std::string::npos);
}

TEST(SensiblePoints, FpNetFeatureIsTheSamplesAndDatabasesRecordTheirFeature) {
  Sample s;
  s.id = "x";
  EXPECT_EQ(test::error_message([&] { fp_net_feature(s); }),
            "sample x has no FP-net feature (its maps were not made by an FP-net with a feature output)");
  s.fp_feature = Eigen::VectorXf::LinSpaced(4, 1, 4);
  EXPECT_EQ(retrieval_feature("fp-net")(s), s.fp_feature);
  EXPECT_EQ(test::error_message([&] { retrieval_feature("eigenfaces"); }),
            "no retrieval feature 'eigenfaces' (map-window or fp-net)");
  const auto dir = test::scratch_dir();
  test::write_text(dir / "old.json", R"({"format": "shr-references", "version": 1, "references": [
      {"feature": [1, 2], "fp": [)" + [] {
        std::string pts;
        for (int k = 0; k < kNumFPs; ++k) pts += std::string(k ? ", " : "") + "[1, 2]";
        return pts;
      }() + "]}]}");
  EXPECT_EQ(load_reference_database((dir / "old.json").string()).feature, "map-window")
      << "databases written before the field";
  test::write_text(dir / "bad.json", R"({"format": "shr-references", "version": 1, "feature": "eigenfaces", "references": []})");
  EXPECT_EQ(test::error_message([&] { load_reference_database((dir / "bad.json").string()); }),
            (dir / "bad.json").string() +
                ": field 'feature' is unknown: no retrieval feature 'eigenfaces' (map-window or fp-net)");
}

TEST(SensiblePoints, SimilarityAlignmentRecoversAKnownTransform) {
  Eigen::Matrix2Xf a(2, 4);
  a << 0, 10, 10, 0, 0, 0, 5, 5;
  const float c = std::cos(0.3f), s = std::sin(0.3f);
  Eigen::Matrix2f r;
  r << c, -s, s, c;
  const Eigen::Matrix2Xf b = ((2.5f * r) * a).colwise() + Eigen::Vector2f(7, -3);
  EXPECT_LT((align_similarity(a, b, a) - b).norm(), 1e-4f);
}

}  // namespace
}  // namespace shr
