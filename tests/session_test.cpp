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
  v.show_panels = false;
  v.show_mesh = false;
  v.map_layer = ui::MapLayer::NfpSum;
  v.map_index = 4;
  v.mesh_opacity = 0.55f;
  v.marker_size = 12;
  v.zoom = 2.5f;
  v.pan = {-30, 12.5f};
  v.sample_index = 7;
  v.move = 123;
  v.policy = PolicyKind::Random;
  v.show_descriptors = v.show_retrieval = true;
  v.inspect = ui::LandmarkRef{false, 7};
  s.references = "/data/references.json";
  v.show_review = true;
  v.review_metric = ui::ReviewMetric::ScoreBest;
  v.review_threshold = 0.25f;
  return s;
}

TEST(Session, RoundTripsEverythingTheViewShows) {
  const ui::Session s = a_session();
  const ui::Session back = ui::parse_session(ui::session_json(s), "test");
  EXPECT_EQ(back.dataset, s.dataset);
  EXPECT_EQ(back.seed, 99u);
  const ui::ViewState &a = s.view, &b = back.view;
  EXPECT_EQ(b.show_panels, a.show_panels);
  EXPECT_EQ(b.show_mesh, a.show_mesh);
  EXPECT_EQ(b.map_layer, a.map_layer);
  EXPECT_EQ(b.map_index, a.map_index);
  EXPECT_EQ(b.mesh_opacity, a.mesh_opacity);
  EXPECT_EQ(b.marker_size, a.marker_size);
  EXPECT_EQ(b.zoom, a.zoom);
  EXPECT_EQ(b.pan, a.pan);
  EXPECT_EQ(b.sample_index, a.sample_index);
  EXPECT_EQ(b.move, a.move);
  EXPECT_EQ(b.policy, a.policy);
  EXPECT_EQ(b.show_descriptors, a.show_descriptors);
  EXPECT_EQ(b.show_sampling_lines, a.show_sampling_lines);
  EXPECT_EQ(b.show_retrieval, a.show_retrieval);
  EXPECT_EQ(b.inspect, a.inspect);
  EXPECT_EQ(back.references, s.references);
  EXPECT_EQ(b.show_review, a.show_review);
  EXPECT_EQ(b.review_metric, a.review_metric);
  EXPECT_EQ(b.review_threshold, a.review_threshold);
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

TEST(Session, ARestoredSessionRendersWhatWasShown) {
  const auto source = test::default_sample_source();
  if (!source) GTEST_SKIP() << "the default model (npm package) is not available here";
  ui::ViewState view;
  view.map_layer = ui::MapLayer::FpMax;
  view.move = 200;
  view.zoom = 1.7f;
  view.pan = {25, -10};
  view.show_occluders = false;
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
