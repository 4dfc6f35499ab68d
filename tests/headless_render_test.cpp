// The viewer's frame rendered headlessly through EGL: golden images, and the overlay drawn
// where core put the landmarks.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "shr/synthetic/synthetic_world.h"
#include "shr/ui/headless.h"
#include "shr/ui/overlay_renderer.h"
#include "shr/ui/sample_source.h"
#include "ui_test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;

// A golden comparison: a pixel differs when any channel is off by more than kChannelLimit;
// at most kPixelBudget of the pixels may differ (drivers differ slightly in rasterisation).
constexpr int kChannelLimit = 32;
constexpr double kPixelBudget = 0.005;

cv::Mat to_bgr(const cv::Mat& rgb) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// Compares `rgb` with tests/golden/NAME.png. SHR_UPDATE_GOLDEN=1 rewrites the reference
// instead. On a mismatch the new image and a diff (differing pixels in red) are written to
// the test output folder.
void expect_matches_golden(const cv::Mat& rgb, const std::string& name) {
  const fs::path golden = fs::path(SHR_TEST_GOLDEN_DIR) / (name + ".png");
  if (const char* update = std::getenv("SHR_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    ASSERT_TRUE(cv::imwrite(golden.string(), to_bgr(rgb)));
    GTEST_SKIP() << "rewrote " << golden;
  }
  const cv::Mat expected = cv::imread(golden.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(expected.empty()) << golden << " is missing (SHR_UPDATE_GOLDEN=1 writes it)";
  const cv::Mat actual = to_bgr(rgb);
  ASSERT_EQ(actual.size(), expected.size());
  cv::Mat diff;
  cv::absdiff(actual, expected, diff);
  std::vector<cv::Mat> channels;
  cv::split(diff, channels);
  cv::Mat worst = cv::max(channels[0], cv::max(channels[1], channels[2]));
  const cv::Mat differing = worst > kChannelLimit;
  const int count = cv::countNonZero(differing);
  const double fraction = static_cast<double>(count) / static_cast<double>(worst.total());
  if (fraction > kPixelBudget) {
    const fs::path out = fs::path(SHR_TEST_OUTPUT_DIR);
    cv::imwrite((out / (name + ".actual.png")).string(), actual);
    cv::Mat marked = expected / 3;
    marked.setTo(cv::Scalar(0, 0, 255), differing);
    cv::imwrite((out / (name + ".diff.png")).string(), marked);
  }
  EXPECT_LE(fraction, kPixelBudget)
      << count << " pixels differ from " << golden << "; see " << name << ".actual.png and " << name
      << ".diff.png in " << SHR_TEST_OUTPUT_DIR;
}

class HeadlessRender : public ::testing::Test {
 protected:
  void SetUp() override {
    source_ = test::default_sample_source();
    if (!source_) GTEST_SKIP() << "the default model (npm package) is not available here";
  }
  ui::HeadlessFrame render(const ui::ViewState& view, int w, int h) {
    return ui::render_headless(*source_, view, w, h);
  }
  std::unique_ptr<ui::GeneratorSource> source_;
};

TEST_F(HeadlessRender, DefaultViewWithPanelsMatchesGolden) {
  const ui::HeadlessFrame f = render(ui::ViewState{}, 1280, 720);
  EXPECT_EQ(f.error, "");
  expect_matches_golden(f.image, "default_view");
}

TEST_F(HeadlessRender, MapLayerWithoutPanelsMatchesGolden) {
  ui::ViewState view;
  view.layers.panels = false;
  view.layers.map = ui::MapLayer::FpMax;
  view.nav.move = std::numeric_limits<int>::max();  // the best hypothesis
  expect_matches_golden(render(view, 640, 480).image, "default_view_fp_maps");
}

TEST_F(HeadlessRender, MidProtocolMoveMatchesGolden) {
  ui::ViewState view;
  view.nav.move = 149;  // move 150: iteration 2, SP 2, step 30
  view.layers.map = ui::MapLayer::NfpSum;
  view.camera.zoom = 1.6f;
  view.camera.pan = {60, 40};
  expect_matches_golden(render(view, 1280, 720).image, "mid_protocol_move");
}

// A move explained: the moved SP with its arrow, FP-net's detections by their visibility
// decisions, the panel's Δs and alternatives, the plots with axes and reference lines.
TEST_F(HeadlessRender, MoveExplanationMatchesGolden) {
  ui::ViewState view;
  view.nav.move = 100;  // move 101: iteration 2, SP 1, step 11
  view.layers.detections = true;
  view.layers.mesh = false;
  view.camera.zoom = 1.5f;
  view.camera.pan = {40, 20};
  expect_matches_golden(render(view, 1280, 860).image, "move_explanation");
}

TEST_F(HeadlessRender, HelpOverlayMatchesGolden) {
  ui::ViewState view;
  view.layers.panels = false;
  view.layers.help = true;
  expect_matches_golden(render(view, 800, 560).image, "help_overlay");
}

// τ's samples and the sampling lines over a zoomed mid-protocol move, with one landmark's
// samples and bits listed in the inspector.
TEST_F(HeadlessRender, DescriptorsAndSamplingLinesMatchGolden) {
  ui::ViewState view;
  view.nav.move = 60;
  view.layers.descriptors = view.layers.sampling_lines = true;
  view.layers.mesh = false;
  view.nav.inspect = ui::LandmarkRef{false, 4};
  view.camera.zoom = 2.2f;
  view.camera.pan = {-40, -160};
  expect_matches_golden(render(view, 1280, 720).image, "descriptors_and_lines");
}

// One FP's map under the best hypothesis, with the map's colour bar and range.
TEST_F(HeadlessRender, MapWithLegendAtTheBestHypothesisMatchesGolden) {
  ui::ViewState view;
  view.nav.move = std::numeric_limits<int>::max();
  view.layers.map = ui::MapLayer::Fp;
  view.layers.map_index = 13;
  expect_matches_golden(render(view, 1280, 720).image, "map_legend_best");
}

// A mid-protocol move compared with FP(All) (orange: it fits the occluded FPs too), the
// residuals to the truth as arrows, and the comparison's figures in the panel.
TEST_F(HeadlessRender, CompareWithFpAllAndResidualsMatchesGolden) {
  ui::ViewState view;
  view.nav.move = 149;
  view.compare.with = ui::CompareWith::FpAll;
  view.layers.residuals = true;
  view.layers.image_opacity = 0.6f;
  expect_matches_golden(render(view, 1280, 900).image, "compare_fp_all");
}

// A what-if is drawn instead of its move; one left behind by a step is dropped.
TEST_F(HeadlessRender, AWhatIfReplacesItsMoveAndAStaleOneIsDropped) {
  const ui::Scene scene = source_->load(0);
  ui::ViewState view;
  view.layers.panels = false;
  view.nav.move = 30;
  const cv::Mat plain = render(view, 400, 300).image;
  ui::WhatIf w = ui::what_if_from(*scene.registration, 30);
  w.sps.col(2) += Eigen::Vector2f(0, 25);
  view.nav.what_if = w;
  EXPECT_GT(cv::norm(render(view, 400, 300).image, plain, cv::NORM_L1), 0.0) << "nothing moved";
  view.nav.what_if->from_move = 29;  // made on another move
  EXPECT_EQ(cv::norm(render(view, 400, 300).image, plain, cv::NORM_L1), 0.0);
}

// With references, the turned default face (yaw 35) starts its SPs by retrieval; the layer
// draws the median shape where core put it.
TEST_F(HeadlessRender, RetrievedShapesAndTheirMedianAreDrawn) {
  SynthConfig c;
  c.occlusion_levels = {0.0f};
  std::vector<Sample> refs;
  for (int i = 0; i < 30; ++i) refs.push_back(synthesize(*test::default_model(), "default", c, 404, i));
  const std::string refs_path = std::string(SHR_TEST_OUTPUT_DIR) + "/retrieval_refs.json";
  save_reference_database(build_reference_database(refs), refs_path);
  RegistrationSettings settings;
  settings.references = refs_path;
  source_->engine().setup = std::make_shared<const RegistrationSetup>(settings);
  const ui::Scene scene = source_->load(0);
  const SpInitialisation& init = scene.registration->trace.init;
  ASSERT_EQ(init.method, "retrieval");
  ASSERT_EQ(init.retrieved.size(), static_cast<size_t>(kRetrievedShapes));
  ui::ViewState view;
  view.layers.panels = view.layers.mesh = view.layers.landmarks = view.layers.occluders = false;
  view.layers.sps = false;
  view.layers.retrieval = true;
  const int w = 800, h = 600;
  const cv::Mat frame = render(view, w, h).image;
  const Eigen::Matrix3f to_fb = ui::image_to_framebuffer(scene.sample.image.size(), view, w, h);
  int found = 0;
  for (int k = 0; k < kNumFPs; ++k) {
    const Eigen::Vector3f p = to_fb * init.median.col(k).homogeneous();
    const cv::Vec3b px = frame.at<cv::Vec3b>(static_cast<int>(std::lround(p.y())),
                                             static_cast<int>(std::lround(p.x())));
    found += std::abs(px[0] - 255 * ui::kMedianColor[0]) < 4 &&
             std::abs(px[2] - 255 * ui::kMedianColor[2]) < 4;
  }
  EXPECT_GE(found, kNumFPs - 2) << "median FPs drawn in their colour (a few may overlap)";
}

TEST_F(HeadlessRender, BaselineHypothesesShowTheirPoseWithoutSps) {
  const ui::Scene scene = source_->load(0);
  const ui::Registration& r = *scene.registration;
  ASSERT_TRUE(r.trace.fp_all.valid && r.trace.fp_vis.valid);
  const ui::HypothesisOverlay all = ui::hypothesis_at(r, ui::kMoveFpAll);
  const ProjectedModel want = project_model(*r.registered->model, r.registered->vertices, r.trace.fp_all.pose);
  EXPECT_TRUE(all.projected.vertices.isApprox(want.vertices));
  EXPECT_EQ(all.sps.cols(), 0);
  EXPECT_EQ(all.score.s, r.trace.fp_all.score.s);
  EXPECT_EQ(ui::hypothesis_at(r, ui::kMoveFpVis).score.s, r.trace.fp_vis.score.s);
  EXPECT_EQ(ui::hypothesis_at(r, ui::kMoveInitial).sps.cols(), 3);
  const Evaluation& e = r.figures;
  ASSERT_TRUE(e.fp_all.nrme && e.fp_vis.nrme && e.initial.nrme);
  EXPECT_GT(*e.fp_all.nrme, *e.fp_vis.nrme);  // FP(Vis) fits better than FP(All) here
  ui::ViewState view;
  view.nav.move = ui::kMoveFpAll;
  EXPECT_EQ(render(view, 320, 240).error, "");
}

TEST_F(HeadlessRender, RegistersWithTheChosenPolicy) {
  ASSERT_TRUE(source_->engine().setup->has_networks()) << source_->engine().setup->problems();
  EXPECT_EQ(source_->engine().setup, ui::shipped_setup()) << "loaded once, shared by every source";
  EXPECT_EQ(source_->load(0).registration->trace.policy, "network");  // the default
  source_->engine().policy = PolicyKind::Greedy;
  EXPECT_EQ(source_->load(0).registration->trace.policy, "greedy");
  // Without networks the user's choice is not replaced by another policy: no registration,
  // and the note says why.
  source_->engine().setup =
      std::make_shared<const RegistrationSetup>(RegistrationSettings{}, std::vector{PolicyKind::Greedy});
  source_->engine().policy = PolicyKind::Network;
  const ui::Scene scene = source_->load(0);
  EXPECT_FALSE(scene.registration);
  EXPECT_NE(scene.note.find("no policy networks"), std::string::npos) << scene.note;
}

TEST_F(HeadlessRender, MarkersAreDrawnWhereTheGroundTruthIs) {
  ui::ViewState view;
  view.layers.panels = false;
  view.layers.mesh = false;
  view.layers.occluders = false;
  view.layers.sps = false;
  const int w = 800, h = 600;
  const cv::Mat frame = render(view, w, h).image;
  const Sample s = source_->load(0).sample;
  const Eigen::Matrix3f to_fb = ui::image_to_framebuffer(s.image.size(), view, w, h);
  int checked = 0;
  for (int i = 0; i < kNumFPs; ++i) {
    if (!s.truth->fp_visibility->visible(i)) continue;  // rings and squares are hollow
    const Eigen::Vector3f p = to_fb * s.truth->fps.col(i).homogeneous();
    const cv::Vec3b c = frame.at<cv::Vec3b>(static_cast<int>(std::lround(p.y())),
                                            static_cast<int>(std::lround(p.x())));
    EXPECT_NEAR(c[0], 255 * ui::kFpColor[0], 3) << fp_layout()[i].name;
    EXPECT_NEAR(c[1], 255 * ui::kFpColor[1], 3) << fp_layout()[i].name;
    EXPECT_NEAR(c[2], 255 * ui::kFpColor[2], 3) << fp_layout()[i].name;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST_F(HeadlessRender, TheSampleIsRegisteredAndItsSpsAreDrawn) {
  const ui::Scene scene = source_->load(0);
  ASSERT_TRUE(scene.registration.has_value()) << scene.note;
  const Trace& t = scene.registration->trace;
  EXPECT_EQ(t.moves.size(), 360u);
  // Move -1 is the initial hypothesis; the best move is the trace's best.
  const ui::HypothesisOverlay initial = ui::hypothesis_at(*scene.registration, -1);
  EXPECT_EQ(initial.sps, t.init.positions);
  EXPECT_FLOAT_EQ(initial.score.s, t.initial.score.s);
  if (t.best_move >= 0) {
    const ui::HypothesisOverlay best = ui::hypothesis_at(*scene.registration, t.best_move);
    EXPECT_FLOAT_EQ(best.score.s, t.best.score.s);
    EXPECT_EQ(best.sp_path.cols(), t.moves[t.best_move].step);
  }
  // The SPs are drawn in their colour where the trace put them.
  ui::ViewState view;
  view.layers.panels = view.layers.mesh = view.layers.landmarks = view.layers.occluders = false;
  const int w = 800, h = 600;
  const cv::Mat frame = render(view, w, h).image;
  const Eigen::Matrix3f to_fb = ui::image_to_framebuffer(scene.sample.image.size(), view, w, h);
  for (int j = 0; j < initial.sps.cols(); ++j) {
    const Eigen::Vector3f p = to_fb * initial.sps.col(j).homogeneous();
    const cv::Vec3b c = frame.at<cv::Vec3b>(static_cast<int>(std::lround(p.y())),
                                            static_cast<int>(std::lround(p.x())));
    EXPECT_NEAR(c[2], 255 * ui::kSpColor[2], 3) << "SP " << j;
    EXPECT_NEAR(c[0], 255 * ui::kSpColor[0], 3) << "SP " << j;
  }
}

TEST_F(HeadlessRender, HidingLayersLeavesOnlyTheBackground) {
  ui::ViewState view;
  view.layers.panels = view.layers.image = view.layers.mesh = view.layers.landmarks = false;
  view.layers.occluders = view.layers.sps = false;
  const cv::Mat frame = render(view, 64, 48).image;
  cv::Mat grey;
  cv::cvtColor(frame, grey, cv::COLOR_RGB2GRAY);
  double lo = 0, hi = 0;
  cv::minMaxLoc(grey, &lo, &hi);
  EXPECT_LE(hi - lo, 0.0) << "a hidden layer was drawn";
}

TEST_F(HeadlessRender, RejectsImpossibleSizes) {
  EXPECT_THROW(render(ui::ViewState{}, 0, 100), std::runtime_error);
  EXPECT_THROW(render(ui::ViewState{}, 100, 100000), std::runtime_error);
}

TEST(HeadlessRenderDataset, ABadSampleIsReportedAndShownInThePanel) {
  const auto dir = test::scratch_dir();
  test::write_text(dir / "broken.json", R"({"format": "shr-sample", "version": 1})");
  ui::DatasetSource source(dir.string());
  const ui::HeadlessFrame f = ui::render_headless(source, ui::ViewState{}, 400, 300);
  EXPECT_NE(f.error.find("broken.json: field 'id' is missing"), std::string::npos) << f.error;
  // The panel shows it: pixels of the error colour in the panel's top rows.
  int reddish = 0;
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 300; ++x) {
      const cv::Vec3b c = f.image.at<cv::Vec3b>(y, x);
      reddish += c[0] > 200 && c[1] < 150 && c[2] < 150;
    }
  }
  EXPECT_GT(reddish, 20);
}

}  // namespace
}  // namespace shr
