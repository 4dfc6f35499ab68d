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

TEST_F(Visibility, IsLearnedWellAboveChance) {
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
