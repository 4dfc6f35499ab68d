#include "shr/registration/visibility.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "shr/registration/sensible_points.h"
#include "synthetic_faces.h"

namespace shr {
namespace {

using Visibility = test::SyntheticFaces;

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

class VisibilityTrainingTest : public Visibility {
 protected:
  VisibilityTraining settings(float test_fraction = 0.25f) const {
    VisibilityTraining t;
    t.test_fraction = test_fraction;
    t.model_fps = [this](const Sample& s) { return registration_model(s).fps; };
    return t;
  }
  // Clean faces and faces 16 % covered, alternating.
  std::vector<Sample> mixed(int count, uint64_t seed) const {
    std::vector<Sample> samples;
    for (int i = 0; i < count; ++i) samples.push_back(sample(seed, i, i % 2 ? 0.16f : 0.0f));
    return samples;
  }
};

TEST_F(VisibilityTrainingTest, IsLearnedWellAboveChance) {
  std::vector<Sample> samples;
  for (int i = 0; i < 60; ++i) samples.push_back(sample(8, i, 0.16f));
  VisibilityReport report;
  train_visibility(samples, settings(), &report);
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

// ζ is chosen for what it costs: replacing the FPs judged occluded by the model's projection
// must not be worse on the training maps than ζ = 1 (which the search also tries), and must
// beat FP-net alone there and on held-out faces, since the covered FPs' maps mislead FP-net.
// The old criterion (the largest error gap) ran ζ to its grid's ends and failed this.
TEST_F(VisibilityTrainingTest, ZetaMinimisesTheErrorOfTheReplacedFPs) {
  VisibilityReport r;
  const VisibilityModel m = train_visibility(mixed(60, 21), settings(), &r);
  EXPECT_LE(r.training_errors.replaced, r.training_errors.replaced_ml + 1e-6f);
  EXPECT_LT(r.training_errors.replaced, r.training_errors.fp_net);
  EXPECT_LT(r.test_errors.replaced, r.test_errors.fp_net);
  EXPECT_LE(r.test_errors.oracle, r.test_errors.fp_net) << "the replacement helps where covered";
  for (int k = 0; k < kNumFPs; ++k) {
    EXPECT_GE(m.zeta[k], 0.1f - 1e-6f) << k;
    EXPECT_LE(m.zeta[k], 10.0f + 1e-4f) << k;
  }
}

TEST_F(VisibilityTrainingTest, ZetaStaysInsideItsBounds) {
  VisibilityTraining t = settings();
  t.zeta_min = 0.5f, t.zeta_max = 2.0f;
  const VisibilityModel m = train_visibility(mixed(30, 22), t);
  for (float z : m.zeta) EXPECT_TRUE(z >= 0.5f - 1e-6f && z <= 2.0f + 1e-5f) << z;
  t.zeta_min = t.zeta_max = 1.0f;
  for (float z : train_visibility(mixed(30, 22), t).zeta) EXPECT_FLOAT_EQ(z, 1.0f);
}

// On clean faces an FP judged occluded only costs (the model's projection is less precise than
// FP-net on a visible point): few may be, and most covered FPs must be found.
TEST_F(VisibilityTrainingTest, CleanFacesKeepTheirFPsAndCoveredOnesAreFound) {
  const VisibilityModel m = train_visibility(mixed(60, 23), settings(0.0f));
  OcclusionDecisions clean, covered;
  for (int i = 0; i < 20; ++i) {
    for (float level : {0.0f, 0.25f}) {
      const Sample s = sample(24, i, level);
      const VisibilityResult v = infer_visibility(m, *s.fp_maps);
      for (int k = 0; k < kNumFPs; ++k)
        (level == 0 ? clean : covered).add(!v.visible[k], !s.truth->fp_visibility->visible(k));
    }
  }
  EXPECT_LT(clean.false_positive, 0.05f * (clean.false_positive + clean.true_negative))
      << "visible FPs judged occluded on clean faces";
  ASSERT_TRUE(covered.recall().has_value());
  EXPECT_GT(*covered.recall(), 0.5f);
  EXPECT_GT(*covered.precision(), 0.6f);
}

TEST(OcclusionDecisions, CountsPrecisionAndRecallOfOccluded) {
  OcclusionDecisions d;
  EXPECT_FALSE(d.precision().has_value());
  EXPECT_FALSE(d.recall().has_value());
  d.add(true, true), d.add(true, false), d.add(false, true), d.add(false, true), d.add(false, false);
  EXPECT_FLOAT_EQ(*d.precision(), 0.5f);
  EXPECT_FLOAT_EQ(*d.recall(), 1.0f / 3.0f);
  EXPECT_FLOAT_EQ(d.accuracy(), 0.4f);
}

TEST(VisibilityTrainingSettings, AreChecked) {
  VisibilityTraining t;
  EXPECT_EQ(test::error_message([&] { train_visibility({}, t); }),
            "visibility training: the registration model's FPs are needed");
  t.model_fps = [](const Sample&) { return Eigen::Matrix3Xf(3, kNumFPs); };
  t.zeta_min = 2, t.zeta_max = 1;
  EXPECT_EQ(test::error_message([&] { train_visibility({}, t); }),
            "visibility training: zeta's bounds must satisfy 0 < min <= max");
}

}  // namespace
}  // namespace shr
