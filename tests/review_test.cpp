// The annotators' dataset review: rows, failures, sorting, the flags CSV, the worker.
#include "shr/ui/review.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "shr/data/face_detection.h"
#include "shr/data/sample_io.h"
#include "shr/evaluation/metrics.h"
#include "shr/synthetic/synthetic_world.h"
#include "shr/ui/commands.h"
#include "shr/ui/headless.h"
#include "ui_test_support.h"

namespace shr {
namespace {

ui::ReviewRow row(int index, std::optional<float> nrme, std::optional<float> s = 0.3f) {
  ui::ReviewRow r;
  r.index = index;
  r.id = "s" + std::to_string(index);
  r.done = true;
  r.nrme_best = nrme;
  r.s_best = s;
  return r;
}

TEST(Review, FailuresByMetricAndThreshold) {
  const std::vector<ui::ReviewRow> rows = {row(0, 0.01f), row(1, 0.05f), row(2, std::nullopt),
                                           row(3, 0.03f, 0.2f), row(4, 0.02f)};
  using ui::ReviewMetric;
  EXPECT_TRUE(ui::is_failure(rows[1], ReviewMetric::NrmeBest, 0.02f));
  EXPECT_FALSE(ui::is_failure(rows[4], ReviewMetric::NrmeBest, 0.02f)) << "at the threshold: no";
  EXPECT_FALSE(ui::is_failure(rows[2], ReviewMetric::NrmeBest, 0.0f)) << "no NRME: never";
  EXPECT_TRUE(ui::is_failure(rows[3], ReviewMetric::ScoreBest, 0.25f)) << "s fails below";
  EXPECT_EQ(ui::next_failure(rows, 0, true, ReviewMetric::NrmeBest, 0.02f), 1);
  EXPECT_EQ(ui::next_failure(rows, 1, true, ReviewMetric::NrmeBest, 0.02f), 3);
  EXPECT_EQ(ui::next_failure(rows, 3, true, ReviewMetric::NrmeBest, 0.02f), std::nullopt);
  EXPECT_EQ(ui::next_failure(rows, 3, false, ReviewMetric::NrmeBest, 0.02f), 1);
  EXPECT_EQ(ui::next_failure(rows, 1, false, ReviewMetric::NrmeBest, 0.02f), std::nullopt);
  EXPECT_EQ(ui::next_failure(rows, -1, true, ReviewMetric::ScoreBest, 0.25f), 3);
}

TEST(Review, SortsByAColumnWithMissingValuesLast) {
  std::vector<ui::ReviewRow> rows = {row(0, 0.03f), row(1, std::nullopt), row(2, 0.01f),
                                     row(3, 0.03f), row(4, 0.02f)};
  rows[4].flagged = true;
  using ui::ReviewColumn;
  EXPECT_EQ(ui::sorted_rows(rows, ReviewColumn::NrmeBest, true), (std::vector<int>{2, 4, 0, 3, 1}));
  EXPECT_EQ(ui::sorted_rows(rows, ReviewColumn::NrmeBest, false), (std::vector<int>{0, 3, 4, 2, 1}));
  EXPECT_EQ(ui::sorted_rows(rows, ReviewColumn::Flag, false).front(), 4);
  rows[0].id = "zeta";
  EXPECT_EQ(ui::sorted_rows(rows, ReviewColumn::Id, true).back(), 0);
  EXPECT_EQ(ui::sorted_rows(rows, ReviewColumn::Index, false), (std::vector<int>{4, 3, 2, 1, 0}));
}

TEST(Review, CsvKeepsFlagsAndNotesAndNamesBadLines) {
  std::vector<ui::ReviewRow> rows = {row(0, 0.0123f), row(1, std::nullopt)};
  rows[0].flagged = true;
  rows[0].note = "chin off, \"see\" the beard";
  rows[0].nme_fp_net = 0.05f, rows[0].nme_shr = 0.03f, rows[0].nme_dlib = 0.045f;
  rows[0].occluded = 0.25f;
  rows[0].pose = Eigen::Vector3f(-40, 5, 2);
  rows[0].delta_nme = -0.01f, rows[0].delta_s = 0.125f;
  rows[0].causes.set(static_cast<size_t>(FailureCause::VisibilityError));
  rows[0].causes.set(static_cast<size_t>(FailureCause::NoPoseFitted));
  rows[1].corrected = true;
  const std::string csv = ui::review_csv(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "id,flagged,note,s_shr,s_fp_vis,nrme_shr,nrme_fp_all,nrme_fp_vis,visibility_errors,"
            "nme_fp_net,nme_shr,nme_dlib,landmark_failures,occluded,yaw,pitch,roll,pose_from,"
            "delta_nme,delta_nrme,delta_s,causes,corrected");
  EXPECT_NE(csv.find("s0,1,\"chin off, \"\"see\"\" the beard\",0.3,,0.0123,,,,"
                     "0.05,0.03,0.045,FP-net;dlib,0.25,-40,5,2,fit,-0.01,,0.125,visibility;no_pose,0\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\ns1,0,,0.3,,,,,,,,,,,,,,,,,,,1\n"), std::string::npos)
      << "unknown: empty; corrected by hand";
  // A file of the version before these columns still gives its flags.
  const auto old = parse_review_flags(
      "id,flagged,note,s_shr,s_fp_vis,nrme_shr,nrme_fp_all,nrme_fp_vis,visibility_errors\n"
      "a,1,look,0.5,0.4,0.01,0.02,0.03,1\n", "old.csv");
  ASSERT_EQ(old.count("a"), 1u);
  EXPECT_TRUE(old.at("a").flagged);
  EXPECT_EQ(old.at("a").note, "look");
  const auto flags = parse_review_flags(csv, "r.csv");
  ASSERT_EQ(flags.size(), 2u);
  EXPECT_TRUE(flags.at("s0").flagged);
  EXPECT_EQ(flags.at("s0").note, rows[0].note);
  EXPECT_FALSE(flags.at("s1").flagged);
  EXPECT_EQ(test::error_message([] { parse_review_flags("name,score\n", "r.csv"); }).rfind(
                "r.csv: not a review CSV", 0),
            0u);
  EXPECT_EQ(test::error_message([] { parse_review_flags("id,flagged,note\na,yes,x\n", "r.csv"); }),
            "r.csv: line 2 is not id,flagged (0 or 1),note,...");
  EXPECT_EQ(test::error_message([] { parse_review_flags("id,flagged,note\na,1,\"open\n", "r.csv"); }),
            "r.csv: line 2 is not id,flagged (0 or 1),note,...");
}

TEST(Review, NotesWithLineBreaksQuotesAndCommasRoundTrip) {
  std::vector<ui::ReviewRow> rows = {row(0, 0.01f), row(1, 0.02f)};
  rows[0].flagged = true;
  rows[0].note = "two lines,\nthe second \"quoted\"\r\nand a third";
  const auto flags = parse_review_flags(ui::review_csv(rows), "r.csv");
  ASSERT_EQ(flags.size(), 2u);
  EXPECT_EQ(flags.at("s0").note, rows[0].note);
  EXPECT_TRUE(flags.at("s0").flagged);
  EXPECT_FALSE(flags.at("s1").flagged) << "the row after a multi-line note is read as a row";
}

TEST(Review, ReadsAReviewThatPythonsCsvModuleWrote) {
  // The bytes of csv.writer(f).writerows(...) in Python 3: \r\n line ends, a note with a
  // newline, a comma and quotes inside one quoted field.
  const std::string python =
      "id,flagged,note\r\n000001,1,\"occluded by a hand,\nsee \"\"left eye\"\"\"\r\n000002,0,\r\n";
  const auto flags = parse_review_flags(python, "r.csv");
  ASSERT_EQ(flags.size(), 2u);
  EXPECT_TRUE(flags.at("000001").flagged);
  EXPECT_EQ(flags.at("000001").note, "occluded by a hand,\nsee \"left eye\"");
  EXPECT_EQ(flags.at("000002").note, "");
  EXPECT_EQ(test::error_message([] { parse_review_flags("id,flagged,note\na,1,x\nb,1,\"open\n\n", "r.csv"); }),
            "r.csv: line 3 is not id,flagged (0 or 1),note,...")
      << "a quote never closed names the line its record starts on";
}

TEST(Review, ARowIsWhatTheViewerWouldShow) {
  const auto source = test::default_sample_source();
  if (!source) GTEST_SKIP() << "the default model (npm package) is not available here";
  const ui::Scene scene = source->load(0);
  ASSERT_TRUE(scene.registration);
  const ui::ReviewRow r = ui::review_row(7, scene);
  const Trace& t = scene.registration->trace;
  EXPECT_EQ(r.index, 7);
  EXPECT_FLOAT_EQ(*r.s_best, t.best.score.s);
  EXPECT_FLOAT_EQ(*r.s_fp_vis, t.fp_vis.score.s);
  ASSERT_GE(t.best_move, 0);
  EXPECT_FLOAT_EQ(*r.nrme_best, scene.registration->figures.move_nrme[static_cast<size_t>(t.best_move)]);
  int errors = 0;
  for (int k = 0; k < kNumFPs; ++k) errors += scene.sample.truth->fp_visibility->visible(k) != t.visible[k];
  EXPECT_EQ(*r.visibility_errors, errors);
  ui::Scene no_maps;
  no_maps.note = "no true mesh: the sample has no true pose (Shift+M: the hypothesis's)";
  EXPECT_EQ(ui::review_row(0, no_maps).problem, "no maps: nothing to register");
}

TEST(Review, RegistersADatasetInTheBackgroundAndKeepsFlags) {
  const auto model = test::default_model();
  if (!model) GTEST_SKIP() << "the default model (npm package) is not available here";
  const auto dir = test::scratch_dir();
  SynthConfig c;
  c.occlusion_levels = {0.09f};
  for (int i = 0; i < 3; ++i) write_sample(dir.string(), synthesize(*model, "default", c, 8, i));
  test::write_text(dir / "000003.json", "{ \"format\": \"shr-sample\", truncated");
  const std::string csv = (dir / "shr-review.csv").string();
  {
    ui::DatasetReview review(ui::DatasetSource(dir.string()).worker_copy(), csv);
    review.wait();
    const auto rows = review.rows();
    ASSERT_EQ(rows.size(), 4u);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(rows[i].s_best && rows[i].nrme_best) << rows[i].problem;
    EXPECT_TRUE(rows[3].done);
    EXPECT_FALSE(rows[3].s_best);
    EXPECT_NE(rows[3].problem.find("000003.json"), std::string::npos) << rows[3].problem;
    review.set_flag(1, true);
    review.set_note(1, "eyes, look again");
  }
  ASSERT_TRUE(std::filesystem::exists(csv));
  ui::DatasetReview again(ui::DatasetSource(dir.string()).worker_copy(), csv);
  const auto rows = again.rows();  // flags are there before anything is registered
  EXPECT_TRUE(rows[1].flagged);
  EXPECT_EQ(rows[1].note, "eyes, look again");
  EXPECT_FALSE(rows[0].flagged);
  test::write_text(csv, "not a review\n");
  EXPECT_THROW(ui::DatasetReview(ui::DatasetSource(dir.string()).worker_copy(), csv),
               std::runtime_error);
}

// The app's landmark baseline reaches the worker; a photo with no face found is tagged so.
TEST(Review, TheTableHasTheAppsBaselineAndTagsFacesNotFound) {
  const auto model = test::default_model();
  if (!model) GTEST_SKIP() << "the default model (npm package) is not available here";
  const auto dir = test::scratch_dir();
  SynthConfig c;
  c.occlusion_levels = {0.09f};
  for (int i = 0; i < 2; ++i) write_sample(dir.string(), synthesize(*model, "default", c, 8, i));
  const std::string unfound = (dir / "000001.json").string();
  ui::DatasetSource source(dir.string(), [unfound](const std::string& path, const auto&) {
    if (path == unfound) throw NoFaceFound(path + ": no face found", cv::Mat(8, 8, CV_8UC3));
    return read_dataset_entry(path);
  });
  source.set_landmark_baseline([](const Sample& s) { return Eigen::Matrix2Xf(s.truth->fps); });
  ui::DatasetReview review(source.worker_copy(), (dir / "shr-review.csv").string());
  review.wait();
  const auto rows = review.rows();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].nme_dlib, 0.0f) << "the baseline's FPs are the truth's";
  EXPECT_FALSE(rows[0].causes[static_cast<size_t>(FailureCause::NoFaceFound)]);
  EXPECT_EQ(rows[1].causes, FailureCauses().set(static_cast<size_t>(FailureCause::NoFaceFound)));
  EXPECT_EQ(rows[1].problem.rfind(unfound + ": no face found", 0), 0u) << rows[1].problem;
  EXPECT_FALSE(rows[1].nme_shr);
}

// Choosing another policy in the viewer registers the table again with it; flags stay.
TEST(Review, AnotherPolicyRegistersTheTableAgain) {
  const auto model = test::default_model();
  if (!model) GTEST_SKIP() << "the default model (npm package) is not available here";
  const auto dir = test::scratch_dir();
  SynthConfig c;
  c.occlusion_levels = {0.09f};
  for (int i = 0; i < 2; ++i) write_sample(dir.string(), synthesize(*model, "default", c, 9, i));
  ui::DatasetSource source(dir.string());
  const std::string csv = (dir / "shr-review.csv").string();
  source.attach_review(std::make_unique<ui::DatasetReview>(source.worker_copy(), csv));
  ASSERT_EQ(source.review()->policy(), PolicyKind::Network);
  source.review()->wait();
  source.review()->set_flag(1, true);
  ui::ViewState view;
  view.review.table = true;
  view.nav.policy = PolicyKind::Greedy;
  ui::render_headless(source, view, 320, 240);
  ui::DatasetReview* again = source.review();
  ASSERT_EQ(again->policy(), PolicyKind::Greedy);
  again->wait();
  const auto rows = again->rows();
  EXPECT_TRUE(rows[1].flagged) << "read back from the CSV";
  source.engine().policy = PolicyKind::Greedy;
  const ui::ReviewRow greedy = ui::review_row(0, source.load(0));
  EXPECT_FLOAT_EQ(*rows[0].s_best, *greedy.s_best) << "the rows are greedy's";
}

// Rows with the new metrics: ΔNME (above 0: SHR made it worse), Δs (below 0), causes.
TEST(Review, AnyMetricAndACauseTagChooseTheFailures) {
  std::vector<ui::ReviewRow> rows = {row(0, 0.01f), row(1, 0.01f), row(2, 0.01f), row(3, 0.01f)};
  rows[0].delta_nme = 0.02f, rows[1].delta_nme = -0.03f, rows[3].delta_nme = 0.005f;
  rows[0].delta_s = 0.1f, rows[1].delta_s = -0.05f;
  rows[2].causes.set(static_cast<size_t>(FailureCause::SpLeftFace));
  rows[3].causes.set(static_cast<size_t>(FailureCause::SpLeftFace));
  rows[3].causes.set(static_cast<size_t>(FailureCause::ContourMisaligned));
  using ui::ReviewMetric;
  const float worse = ui::default_threshold(ReviewMetric::DeltaNme);
  EXPECT_EQ(worse, 0.0f);
  EXPECT_EQ(ui::next_failure(rows, -1, true, ReviewMetric::DeltaNme, worse), 0);
  EXPECT_EQ(ui::next_failure(rows, 0, true, ReviewMetric::DeltaNme, worse), 3) << "row 2 has no ΔNME";
  EXPECT_EQ(ui::next_failure(rows, -1, true, ReviewMetric::DeltaNme, worse, FailureCause::SpLeftFace), 3);
  EXPECT_EQ(ui::next_failure(rows, 3, false, ReviewMetric::DeltaNme, worse, FailureCause::SpLeftFace),
            std::nullopt);
  EXPECT_EQ(ui::next_failure(rows, -1, true, ReviewMetric::DeltaS, 0.0f), 1) << "Δs fails below";
  EXPECT_EQ(ui::default_threshold(ReviewMetric::NmeShr), kFailureNme);
  using ui::ReviewColumn;
  EXPECT_EQ(ui::sorted_rows(rows, ReviewColumn::DeltaNme, true), (std::vector<int>{1, 3, 0, 2}));
  EXPECT_EQ(ui::sorted_rows(rows, ReviewColumn::Causes, false), (std::vector<int>{3, 2, 0, 1}));
  EXPECT_EQ(ui::sorted_rows(rows, ReviewColumn::DeltaNme, false, FailureCause::SpLeftFace),
            (std::vector<int>{3, 2})) << "only the tagged rows, missing values last";
  EXPECT_TRUE(ui::sorted_rows(rows, ReviewColumn::Index, true, FailureCause::NoFaceFound).empty());
}

TEST(Review, LandmarkFailuresAreTheMethodsAboveThePapersThreshold) {
  ui::ReviewRow r = row(0, std::nullopt);
  EXPECT_TRUE(ui::landmark_failures(r).empty());
  EXPECT_EQ(ui::column_value(r, ui::ReviewColumn::Failures), std::nullopt) << "no landmarks";
  r.nme_fp_net = 0.041f, r.nme_shr = 0.04f, r.nme_dlib = 0.1f;
  EXPECT_EQ(ui::landmark_failures(r), (std::vector<std::string>{"FP-net", "dlib"})) << "0.04 itself passes";
  EXPECT_EQ(ui::column_value(r, ui::ReviewColumn::Failures), 2.0f);
  r.pose = Eigen::Vector3f(30, -10, 4);
  EXPECT_EQ(ui::column_value(r, ui::ReviewColumn::Pitch), -10.0f);
}

// A registered synthetic face whose hypotheses are set by hand, so that every figure of its
// row is known: FP(Vis) 0.05 ω to the right of the true pose, the best hypothesis at it;
// FP-net's detections all 0.03 ω below the truth; dlib's 0.02 ω left of it.
TEST(Review, ARowOfAKnownRegistrationHasKnownFigures) {
  const auto source = test::default_sample_source();
  if (!source) GTEST_SKIP() << "the default model (npm package) is not available here";
  ui::Scene scene = source->load(0);
  ASSERT_TRUE(scene.registration && scene.registration->registered);
  ui::Registration& r = *scene.registration;
  Sample& s = scene.sample;
  Trace& t = r.trace;
  const float omega = s.omega();
  t.best.pose = t.fp_vis.pose = s.truth->pose->camera;
  t.fp_vis.pose.translation.x() += 0.05f * omega;
  t.best.valid = t.fp_vis.valid = true;
  t.best.fallback = t.fp_vis.fallback = false;
  t.best.score.s = 0.75f, t.fp_vis.score.s = 0.5f;
  t.shape.reset();  // FP-net+SHR's hidden FPs: the best hypothesis's projection
  t.detected_fps = s.truth->fps;
  t.detected_fps.row(1).array() += 0.03f * omega;
  int hidden = 0;
  for (int k = 0; k < kNumFPs; ++k) {
    t.visible[k] = s.truth->fp_visibility->visible(k);
    hidden += !t.visible[k];
  }
  ASSERT_GT(hidden, 0) << "the default sample hides some FPs";
  t.best_move = -1;
  for (size_t j = 0; j < t.sp_fps.size(); ++j)
    t.init.positions.col(static_cast<Eigen::Index>(j)) = s.truth->fps.col(t.sp_fps[j]);
  r.figures = evaluate(s, *r.registered, t);
  Eigen::Matrix2Xf dlib = s.truth->fps;
  dlib.row(0).array() -= 0.02f * omega;

  const ui::ReviewRow row = ui::review_row(3, scene, dlib);
  EXPECT_NEAR(*row.nme_fp_net, 0.03f, 1e-5f);
  EXPECT_NEAR(*row.nme_shr, 0.03f * (kNumFPs - hidden) / kNumFPs, 1e-4f) << "hidden FPs projected right";
  EXPECT_NEAR(*row.nme_dlib, 0.02f, 1e-5f);
  EXPECT_FLOAT_EQ(*row.occluded, static_cast<float>(hidden) / kNumFPs);
  EXPECT_TRUE(row.pose_from_truth);
  EXPECT_TRUE(row.pose->isApprox(Eigen::Vector3f(35, -8, 6), 1e-4f)) << "the default sample's true pose";
  EXPECT_NEAR(*row.delta_nme, -0.05f, 1e-4f);
  EXPECT_NEAR(*row.delta_nrme, -0.05f, 1e-4f);
  EXPECT_FLOAT_EQ(*row.delta_s, 0.25f);
  EXPECT_TRUE(row.causes.none()) << row.causes;
  EXPECT_TRUE(ui::landmark_failures(row).empty());

  // A photo: no true pose, so the pose is the best hypothesis's fit and there is no ΔNRME;
  // one wrong visibility decision is tagged.
  s.truth->pose.reset();
  t.visible[0] = !t.visible[0];
  r.figures = evaluate(s, *r.registered, t);
  const ui::ReviewRow photo = ui::review_row(3, scene);
  EXPECT_FALSE(photo.pose_from_truth);
  EXPECT_TRUE(photo.pose->isApprox(t.best.pose.angles(), 1e-5f));
  EXPECT_FALSE(photo.delta_nrme);
  EXPECT_NEAR(*photo.delta_nme, -0.05f, 1e-4f);
  EXPECT_FALSE(photo.nme_dlib) << "no baseline given";
  EXPECT_EQ(photo.causes, FailureCauses().set(static_cast<size_t>(FailureCause::VisibilityError)));
}

TEST(Commands, ReviewCommandsAreLeftForTheReviewsOwner) {
  ui::Scene s;
  ui::ViewState v;
  apply(ui::Command::NextFailure, v, s);
  EXPECT_EQ(v.requests.review, ui::Command::NextFailure);
  apply(ui::Command::ToggleFlag, v, s);
  EXPECT_EQ(v.requests.review, ui::Command::ToggleFlag);
  apply(ui::Command::ToggleReview, v, s);
  EXPECT_TRUE(v.review.table);
}

}  // namespace
}  // namespace shr
