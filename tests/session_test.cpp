#include "shr/ui/session.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "shr/ui/headless.h"
#include "shr/ui/review.h"
#include "ui_test_support.h"

namespace shr {
namespace {

ui::Session a_session() {
  ui::Session s;
  s.dataset = "/data/occluded25";
  s.seed = 99;
  ui::ViewState& v = s.view;
  v.layers.panels = false;
  v.layers.mesh = false;
  v.layers.map = ui::MapLayer::NfpSum;
  v.layers.map_index = 4;
  v.layers.mesh_opacity = 0.55f;
  v.layers.marker_size = 12;
  v.camera.zoom = 2.5f;
  v.camera.pan = {-30, 12.5f};
  v.nav.sample_index = 7;
  v.nav.move = 123;
  v.nav.policy = PolicyKind::Random;
  v.layers.descriptors = v.layers.retrieval = true;
  v.nav.inspect = ui::LandmarkRef{false, 7};
  s.references = "/data/references.json";
  v.review.table = true;
  v.review.metric = ui::ReviewMetric::ScoreBest;
  v.review.threshold = 0.25f;
  return s;
}

TEST(Session, RoundTripsEverythingTheViewShows) {
  const ui::Session s = a_session();
  const ui::Session back = ui::parse_session(ui::session_json(s), "test");
  EXPECT_EQ(back.dataset, s.dataset);
  EXPECT_EQ(back.seed, 99u);
  const ui::ViewState &a = s.view, &b = back.view;
  EXPECT_EQ(b.layers.panels, a.layers.panels);
  EXPECT_EQ(b.layers.mesh, a.layers.mesh);
  EXPECT_EQ(b.layers.map, a.layers.map);
  EXPECT_EQ(b.layers.map_index, a.layers.map_index);
  EXPECT_EQ(b.layers.mesh_opacity, a.layers.mesh_opacity);
  EXPECT_EQ(b.layers.marker_size, a.layers.marker_size);
  EXPECT_EQ(b.camera.zoom, a.camera.zoom);
  EXPECT_EQ(b.camera.pan, a.camera.pan);
  EXPECT_EQ(b.nav.sample_index, a.nav.sample_index);
  EXPECT_EQ(b.nav.move, a.nav.move);
  EXPECT_EQ(b.nav.policy, a.nav.policy);
  EXPECT_EQ(b.layers.descriptors, a.layers.descriptors);
  EXPECT_EQ(b.layers.sampling_lines, a.layers.sampling_lines);
  EXPECT_EQ(b.layers.retrieval, a.layers.retrieval);
  EXPECT_EQ(b.nav.inspect, a.nav.inspect);
  EXPECT_EQ(back.references, s.references);
  EXPECT_EQ(b.review.table, a.review.table);
  EXPECT_EQ(b.review.metric, a.review.metric);
  EXPECT_EQ(b.review.threshold, a.review.threshold);
}

TEST(Session, BadFilesNameTheFieldThatIsWrong) {
  EXPECT_EQ(test::error_message([] { ui::load_session("/nonexistent/s.json"); }),
            "/nonexistent/s.json: cannot open session file");
  EXPECT_NE(test::error_message([] { ui::parse_session(R"({"format":"shr-policy"})", "s.json"); })
                .find("s.json: not a session file"),
            std::string::npos);
  EXPECT_EQ(test::error_message([] {
              ui::parse_session(R"({"format":"shr-session","version":1,"policy":"smart"})", "s.json");
            }),
            "s.json: field 'policy' is not network, greedy or random");
  EXPECT_EQ(test::error_message([] {
              ui::parse_session(
                  R"({"format":"shr-session","version":1,"layers":{"map":"depth"}})", "s.json");
            }),
            "s.json: field 'layers.map' names no map layer");
  EXPECT_EQ(test::error_message([] {
              ui::parse_session(R"({"format":"shr-session","version":1,"inspect":"fp:40"})", "s.json");
            }),
            "s.json: field 'inspect' is not fp:K or nfp:K");
  EXPECT_NE(test::error_message([] { ui::parse_session("{not json", "s.json"); })
                .find("s.json: malformed session"),
            std::string::npos);
}

TEST(Session, AWrongTypeOrAMissingFieldNamesTheFileAndTheField) {
  EXPECT_EQ(test::error_message([] {
              ui::parse_session(R"({"format":"shr-session","version":1,"layers":{"mesh":3}})",
                                "s.json");
            }),
            "s.json: field 'layers.mesh' is a number, not a boolean");
  EXPECT_EQ(test::error_message([] {
              ui::parse_session(R"({"format":"shr-session","version":1,"camera":{"pan":[1]}})",
                                "s.json");
            }),
            "s.json: field 'camera.pan' has 1 elements, not 2");
  EXPECT_EQ(test::error_message([] { ui::parse_session(R"({"format":"shr-session"})", "s.json"); }),
            "s.json: field 'version' is missing");
}

TEST(Session, AnOldSessionFileLoadsItsLayers) {
  const std::string dir = std::string(SHR_TEST_GOLDEN_DIR) + "/../data";
  const ui::ViewState v = ui::load_session(dir + "/best_fp_maps.session.json").view;
  EXPECT_FALSE(v.layers.panels);
  EXPECT_FALSE(v.layers.occluders);
  EXPECT_TRUE(v.layers.mesh && v.layers.sps);  // absent: as by default
  EXPECT_EQ(v.layers.map, ui::MapLayer::FpMax);
  EXPECT_EQ(v.nav.move, 200);
  EXPECT_EQ(v.nav.policy, PolicyKind::Greedy);
  EXPECT_EQ(v.camera.zoom, 1.5f);
  EXPECT_EQ(v.camera.pan, Eigen::Vector2f(20, -10));
}

TEST(Session, KeepsTheGeneratorSettingsThePanelEdits) {
  ui::Session s;
  s.generator.pose.fixed = Eigen::Vector3f(-60, 12, -4);
  s.generator.occlusion_levels = {0.09f};
  const ui::Session back = ui::parse_session(ui::session_json(s), "test");
  ASSERT_TRUE(back.generator.pose.fixed);
  EXPECT_EQ(*back.generator.pose.fixed, Eigen::Vector3f(-60, 12, -4));
  EXPECT_EQ(back.generator.occlusion_levels, std::vector<float>{0.09f});
  s.generator.pose.fixed.reset();  // "fixed pose" unticked: drawn at random
  EXPECT_FALSE(ui::parse_session(ui::session_json(s), "test").generator.pose.fixed);
}

TEST(Session, AnOldSessionWithoutGeneratorSettingsHasTheDefaultOnes) {
  const std::string dir = std::string(SHR_TEST_GOLDEN_DIR) + "/../data";
  const SynthConfig g = ui::load_session(dir + "/best_fp_maps.session.json").generator;
  ASSERT_TRUE(g.pose.fixed);
  EXPECT_EQ(*g.pose.fixed, Eigen::Vector3f(35, -8, 6));  // the viewer's default sample
  EXPECT_EQ(g.occlusion_levels, std::vector<float>{0.16f});
}

TEST(Session, BadGeneratorSettingsNameTheField) {
  EXPECT_EQ(test::error_message([] {
              ui::parse_session(
                  R"({"format":"shr-session","version":1,"generator":{"pose":[10,0]}})", "s.json");
            }),
            "s.json: field 'generator.pose' has 2 elements, not 3");
  EXPECT_NE(test::error_message([] {
              ui::parse_session(
                  R"({"format":"shr-session","version":1,"generator":{"occlusion_levels":[1.5]}})",
                  "s.json");
            }).find("s.json: field 'generator' holds a setting out of range"),
            std::string::npos);
}

TEST(Session, ASampleIndexPastIntIsRefusedNotWrapped) {
  // 2^40 was read as sample 0.
  EXPECT_EQ(test::error_message([] {
              ui::parse_session(R"({"format":"shr-session","version":1,"sample":1099511627776})", "s.json");
            }),
            "s.json: field 'sample' is out of range (1099511627776)");
}

TEST(Session, ARestoredGeneratorMakesTheSavedSample) {
  auto model = test::default_model();
  if (!model) GTEST_SKIP() << "the default model (npm package) is not available here";
  ui::Session s;
  s.generator.pose.fixed = Eigen::Vector3f(-60, 0, 0);
  const std::string path = (test::scratch_dir() / "generator.session.json").string();
  ui::save_session(path, s);
  ui::GeneratorSource source(std::move(*model), "default", ui::load_session(path).generator, s.seed);
  EXPECT_FLOAT_EQ(source.load(0).sample.truth->pose->yaw, -60.0f);
}

TEST(Session, ARestoredSessionRendersWhatWasShown) {
  const auto source = test::default_sample_source();
  if (!source) GTEST_SKIP() << "the default model (npm package) is not available here";
  ui::ViewState view;
  view.layers.map = ui::MapLayer::FpMax;
  view.nav.move = 200;
  view.camera.zoom = 1.7f;
  view.camera.pan = {25, -10};
  view.layers.occluders = false;
  ui::Session s;
  s.view = view;
  const std::string path = (test::scratch_dir() / "view.session.json").string();
  ui::save_session(path, s);
  const cv::Mat before = ui::render_headless(*source, view, 640, 400).image;
  const cv::Mat after = ui::render_headless(*source, ui::load_session(path).view, 640, 400).image;
  ASSERT_EQ(before.size(), after.size());
  EXPECT_EQ(cv::norm(before, after, cv::NORM_INF), 0.0);
  // ... and it is not the default view.
  EXPECT_GT(cv::norm(before, ui::render_headless(*source, ui::ViewState{}, 640, 400).image,
                     cv::NORM_INF),
            0.0);
}

}  // namespace
}  // namespace shr
