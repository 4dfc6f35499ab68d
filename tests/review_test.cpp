// The annotators' dataset review: rows, failures, sorting, the flags CSV, the worker.
#include "shr/ui/review.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "shr/data/sample_io.h"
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
  rows[1].corrected = true;
  const std::string csv = ui::review_csv(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "id,flagged,note,s_shr,s_fp_vis,nrme_shr,nrme_fp_all,nrme_fp_vis,visibility_errors,"
            "corrected");
  EXPECT_NE(csv.find("s0,1,\"chin off, \"\"see\"\" the beard\",0.3,,0.0123,,,,0\n"), std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\ns1,0,,0.3,,,,,,1\n"), std::string::npos) << "corrected by hand" << csv;
  const auto flags = ui::parse_review_flags(csv, "r.csv");
  ASSERT_EQ(flags.size(), 2u);
  EXPECT_TRUE(flags.at("s0").flagged);
  EXPECT_EQ(flags.at("s0").note, rows[0].note);
  EXPECT_FALSE(flags.at("s1").flagged);
  EXPECT_EQ(test::error_message([] { ui::parse_review_flags("name,score\n", "r.csv"); }).rfind(
                "r.csv: not a review CSV", 0),
            0u);
  EXPECT_EQ(test::error_message([] { ui::parse_review_flags("id,flagged,note\na,yes,x\n", "r.csv"); }),
            "r.csv: line 2 is not id,flagged (0 or 1),note,...");
  EXPECT_EQ(test::error_message([] { ui::parse_review_flags("id,flagged,note\na,1,\"open\n", "r.csv"); }),
            "r.csv: line 2 is not id,flagged (0 or 1),note,...");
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
