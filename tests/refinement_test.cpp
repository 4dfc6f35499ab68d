#include "shr/registration/refinement.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "shr/evaluation/metrics.h"
#include "shr/synthetic/synthetic_world.h"
#include "shr/registration/trace_io.h"
#include "test_support.h"

namespace shr {
namespace {

class Refinement : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = test::default_model();
    if (!model_) GTEST_SKIP() << "the default model (npm package) is not available here";
    visibility_ = default_visibility_model();
  }
  Sample sample(uint64_t seed, int index, float occlusion = 0.16f) const {
    SynthConfig c;
    c.occlusion_levels = {occlusion};
    c.pose.yaw_max = 45;
    return synthesize(*model_, "default", c, seed, index);
  }
  RegistrationModel registration_model(const Sample& s) const {
    return RegistrationModel(*model_, model_->shape(s.truth->identity, s.truth->expression));
  }
  std::optional<FaceModel> model_;
  VisibilityModel visibility_;
};

TEST_F(Refinement, VisitsNT1T2HypothesesAndReturnsTheBest) {
  const Sample s = sample(1, 0);
  const RegistrationModel m = registration_model(s);
  GreedyPolicy greedy;
  RefinementParams p;
  const Trace t = refine({s, m, visibility_}, greedy, p);
  ASSERT_EQ(t.moves.size(), 3u * 30u * 4u);
  float best = t.initial.score.s;
  int best_index = -1;
  for (size_t i = 0; i < t.moves.size(); ++i) {
    const Move& mv = t.moves[i];
    EXPECT_EQ(mv.iteration, static_cast<int>(i / 90));
    EXPECT_EQ(mv.sp, static_cast<int>(i / 30 % 3));
    EXPECT_EQ(mv.step, static_cast<int>(i % 30 + 1));
    EXPECT_EQ(mv.state.size(), 544);
    if (mv.score.s > best) best = mv.score.s, best_index = static_cast<int>(i);
  }
  EXPECT_EQ(t.best_move, best_index);
  EXPECT_FLOAT_EQ(t.best.score.s, best);
  EXPECT_GE(t.best.score.s, t.initial.score.s);  // never below the start
}

TEST_F(Refinement, GreedyNeverEndsBelowItsStartAndImprovesOnAverage) {
  GreedyPolicy greedy;
  double gain = 0;
  for (int i = 0; i < 6; ++i) {
    const Sample s = sample(2, i, 0.25f);
    const RegistrationModel m = registration_model(s);
    const Trace t = refine({s, m, visibility_}, greedy);
    EXPECT_GE(t.best.score.s, t.initial.score.s);
    gain += t.best.score.s - t.initial.score.s;
    // Moves are ε2 · ω pixels.
    const Eigen::Vector2f d = t.moves[0].sp_positions.col(0) - t.init.positions.col(0);
    EXPECT_NEAR(d.norm(), 0.01f * s.omega(), 1e-3f);
  }
  EXPECT_GT(gain, 0.0);
}

TEST_F(Refinement, IsDeterministicAndTheTraceRoundTrips) {
  const Sample s = sample(3, 1);
  const RegistrationModel m = registration_model(s);
  RandomPolicy random;
  RefinementParams p;
  p.seed = 9;
  p.iterations = 2;
  const Trace a = refine({s, m, visibility_}, random, p),
              b = refine({s, m, visibility_}, random, p);
  ASSERT_EQ(a.moves.size(), b.moves.size());
  for (size_t i = 0; i < a.moves.size(); ++i) {
    EXPECT_EQ(a.moves[i].action, b.moves[i].action);
    EXPECT_EQ(a.moves[i].score.s, b.moves[i].score.s);
  }
  const auto dir = test::scratch_dir();
  write_trace((dir / "t.json").string(), a);
  const Trace r = read_trace((dir / "t.json").string());
  EXPECT_EQ(r.moves.size(), a.moves.size());
  EXPECT_EQ(r.best_move, a.best_move);
  EXPECT_EQ(r.moves[17].action, a.moves[17].action);
  EXPECT_NEAR(r.moves[17].score.s, a.moves[17].score.s, 1e-6f);
  EXPECT_EQ(r.moves[17].state, a.moves[17].state);
  EXPECT_EQ(r.visible, a.visible);
  EXPECT_EQ(r.f1, a.f1);
  EXPECT_EQ(r.f2, a.f2);
  EXPECT_EQ(r.init.method, a.init.method);
  EXPECT_LT((r.best.pose.rotation - a.best.pose.rotation).norm(), 1e-5f);
  test::write_text(dir / "bad.json", R"({"format": "shr-trace", "version": 1, "sample": 3})");
  EXPECT_EQ(test::error_message([&] { read_trace((dir / "bad.json").string()); }),
            (dir / "bad.json").string() + ": field 'sample' is a number, not a string");
}

// What-if scoring: SPs and detections at the true FPs recover the true pose and its score;
// a visibility decision flipped moves that FP between s1 and s2; too few points: invalid.
TEST_F(Refinement, ScoresAHypothesisAsTheRefinementDoes) {
  const Sample s = sample(6, 0, 0.0f);
  const RegistrationModel m = registration_model(s);
  const ScoreMaps maps = ScoreMaps::from(s);
  const std::vector<int> sp_fps = default_sp_fps();
  const Eigen::Matrix2Xf truth = s.truth->fps;
  Eigen::Matrix2Xf sps(2, 3);
  for (int j = 0; j < 3; ++j) sps.col(j) = truth.col(sp_fps[static_cast<size_t>(j)]);
  std::array<bool, kNumFPs> all;
  all.fill(true);
  const ScoredPose p = score_hypothesis(m, maps, {sp_fps, sps, truth, all, all});
  ASSERT_TRUE(p.valid);
  const WeakPerspective& true_pose = s.truth->pose->camera;
  EXPECT_LT((project_hypothesis(m, p.pose).fps - truth).cwiseAbs().maxCoeff(), 1e-2f);
  EXPECT_NEAR(p.pose.scale, true_pose.scale, 1e-4f * true_pose.scale);
  const AlignmentScore at_truth = alignment_score(maps, project_hypothesis(m, true_pose), all);
  EXPECT_NEAR(p.score.s, at_truth.s, 1e-4f);
  EXPECT_EQ(p.score.s2, 0.0f) << "no FP is judged occluded";

  std::array<bool, kNumFPs> nose_hidden = all;
  nose_hidden[13] = false;
  const ScoredPose q = score_hypothesis(m, maps, {sp_fps, sps, truth, nose_hidden, nose_hidden});
  const float nose = sample_bilinear(maps.fp.maps[13],
                                     maps.fp.to_map(project_hypothesis(m, q.pose).fps.col(13)));
  EXPECT_NEAR(q.score.s2, nose, 1e-5f) << "s2 is the one occluded FP's value";
  EXPECT_NEAR(q.score.s1 * 18 + nose, p.score.s1 * 19, 2e-3f);

  std::array<bool, kNumFPs> none{};
  const std::vector<int> no_sps;
  const ScoredPose invalid = score_hypothesis(m, maps, {no_sps, Eigen::Matrix2Xf(2, 0), truth, none, all});
  EXPECT_FALSE(invalid.valid);
  EXPECT_EQ(invalid.score.s, -std::numeric_limits<float>::infinity());
}

TEST_F(Refinement, RejectsBadInput) {
  const Sample s = sample(4, 0);
  const RegistrationModel m = registration_model(s);
  GreedyPolicy greedy;
  RefinementParams p;
  p.steps = 0;
  EXPECT_THROW(refine({s, m, visibility_}, greedy, p), std::invalid_argument);
  p = RefinementParams{};
  p.sp_fps = {25};
  EXPECT_THROW(refine({s, m, visibility_}, greedy, p), std::invalid_argument);
  Sample no_maps = s;
  no_maps.fp_maps.reset();
  EXPECT_THROW(refine({no_maps, m, visibility_}, greedy), std::invalid_argument);
  Sample nan_maps = s;
  nan_maps.fp_maps->maps[3].at<float>(2, 2) = std::nanf("");
  EXPECT_THROW(refine({nan_maps, m, visibility_}, greedy), std::invalid_argument);
}

TEST_F(Refinement, NrmeIsZeroAtTheTruePoseAndGrowsAway) {
  const Sample s = sample(5, 0);
  const RegistrationModel m = registration_model(s);
  EXPECT_NEAR(nrme(m, s.truth->pose->camera, *s.truth, s.omega()), 0.0f, 1e-5f);
  WeakPerspective off = s.truth->pose->camera;
  off.translation.x() += 0.05f * s.omega();
  EXPECT_NEAR(nrme(m, off, *s.truth, s.omega()), 0.05f, 1e-4f);  // every point moved by 0.05 ω
  Eigen::Matrix2Xf a(2, 2), b(2, 2);
  a << 0, 0, 0, 0;
  b << 3, 0, 4, 10;
  EXPECT_FLOAT_EQ(nme(a, b, 5.0f), (5.0f + 10.0f) / 2 / 5.0f);
  EXPECT_FLOAT_EQ(failure_rate({0.01f, 0.05f, 0.02f, 0.3f}, 0.04f), 0.5f);
  EXPECT_TRUE(point_errors(a, b, 5.0f).isApprox(Eigen::Vector2f(1.0f, 2.0f)));
  // FP-net+SHR: the detections where visible, the model's projection where judged occluded.
  const Eigen::Matrix2Xf detected = Eigen::Matrix2Xf::Zero(2, kNumFPs);
  const Eigen::Matrix2Xf projected = Eigen::Matrix2Xf::Ones(2, kNumFPs);
  std::array<bool, kNumFPs> visible;
  visible.fill(true);
  visible[4] = false;
  const Eigen::Matrix2Xf shr = shr_landmarks(detected, visible, projected);
  EXPECT_EQ(shr.col(4), Eigen::Vector2f(1, 1));
  EXPECT_EQ(shr.col(3), Eigen::Vector2f(0, 0));
  EXPECT_EQ(shr.cwiseAbs().sum(), 2.0f);
}

TEST_F(Refinement, TurnedFacesInitialiseSpsByRetrieval) {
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

TEST(VisibilityModelFile, RoundTripsAndRejectsMalformedFiles) {
  VisibilityModel m;
  m.t2 = 0.35f;
  m.zeta[4] = 2.5f;
  m.occluded.mean = Eigen::Vector2f(0.1f, 0.02f);
  const auto dir = test::scratch_dir();
  save_visibility_model(m, (dir / "v.json").string());
  const VisibilityModel r = load_visibility_model((dir / "v.json").string());
  EXPECT_FLOAT_EQ(r.t2, 0.35f);
  EXPECT_FLOAT_EQ(r.zeta[4], 2.5f);
  EXPECT_FLOAT_EQ(r.occluded.mean.y(), 0.02f);
  test::write_text(dir / "bad.json", R"({"format": "shr-visibility", "version": 1, "t2": 0.3})");
  EXPECT_EQ(test::error_message([&] { load_visibility_model((dir / "bad.json").string()); }),
            (dir / "bad.json").string() + ": field 'epsilon1' is missing");
}

// A network run names the files its maps go with in the sample's provenance; registration
// takes its visibility model and references from there.
TEST(VisibilityModelFile, TheMapsProvenanceNamesTheirDetectorsModels) {
  const auto dir = test::scratch_dir();
  VisibilityModel m;
  m.t2 = 0.55f;
  save_visibility_model(m, (dir / "v.json").string());
  Sample s;
  EXPECT_EQ(maps_visibility_model(s), nullptr) << "no provenance";
  s.provenance = R"({"made_by": "shr maps"})";
  EXPECT_EQ(maps_visibility_model(s), nullptr);
  EXPECT_EQ(maps_reference_database(s), nullptr);
  s.provenance = nlohmann::json{{"maps", {{"visibility", (dir / "v.json").string()}}}}.dump();
  ASSERT_NE(maps_visibility_model(s), nullptr);
  EXPECT_FLOAT_EQ(maps_visibility_model(s)->t2, 0.55f);
  EXPECT_EQ(maps_visibility_model(s), maps_visibility_model(s)) << "loaded once";
  s.provenance = nlohmann::json{{"maps", {{"references", (dir / "none.json").string()}}}}.dump();
  EXPECT_EQ(test::error_message([&] { maps_reference_database(s); }),
            (dir / "none.json").string() + ": cannot open the reference database");
}

TEST_F(Refinement, VisibilityIsLearnedWellAboveChance) {
  std::vector<Sample> samples;
  for (int i = 0; i < 60; ++i) samples.push_back(sample(8, i, 0.16f));
  VisibilityReport report;
  train_visibility(samples, 0.25f, &report);
  const float chance = std::max(report.occluded_fraction, 1 - report.occluded_fraction);
  EXPECT_GT(report.test_accuracy, chance + 0.1f) << "chance " << chance;
  EXPECT_GT(report.test_maps, 200);
  // The shipped default model does as well on these.
  int right = 0, total = 0;
  for (const Sample& s : samples) {
    const VisibilityResult v = infer_visibility(visibility_, *s.fp_maps);
    for (int k = 0; k < kNumFPs; ++k, ++total)
      right += v.visible[k] == s.truth->fp_visibility->visible(k);
  }
  EXPECT_GT(static_cast<float>(right) / total, chance + 0.1f);
}

}  // namespace
}  // namespace shr
