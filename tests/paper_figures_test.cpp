#include "shr/report/paper_figures.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "shr/evaluation/statistics.h"
#include "test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

ResultRow pose_row(const std::string& id, float occlusion, const std::string& method, float s, float nrme) {
  ResultRow r;
  r.id = id, r.occlusion = occlusion, r.method = method, r.s = s, r.nrme = nrme;
  return r;
}

// Ten faces at 0 % and the same ten at 25 % (the same ids, as one photo occluded at several
// levels): with no occlusion every FP is visible, so FP(Vis) is FP(All); SHR lowers the error
// by 0.005 everywhere, and at 25 % FP(All) is 0.02 worse.
std::vector<ResultRow> registrations() {
  std::vector<ResultRow> rows;
  for (int level : {0, 25}) {
    for (int i = 0; i < 10; ++i) {
      const std::string id = std::to_string(i);
      const float base = 0.02f + 0.001f * i, occ = level / 100.0f;
      rows.push_back(pose_row(id, occ, kFpAllMethod, 0.25f, base + (level ? 0.02f : 0)));
      rows.push_back(pose_row(id, occ, kFpVisMethod, 0.25f, base));
      rows.push_back(pose_row(id, occ, shr_method("network"), 0.26f, base - 0.005f));
      rows.push_back(pose_row(id, occ, shr_method("greedy"), 0.28f, base - 0.004f));
      Eigen::VectorXf errors = Eigen::VectorXf::Constant(19, level ? 0.05f : 0.02f);
      std::array<bool, kNumFPs> occluded{};
      if (level) occluded[0] = occluded[1] = true;
      rows.push_back(landmark_row(id, occ, kFpNetMethod, errors, occluded));
      errors.head(2).setConstant(0.01f);
      rows.push_back(landmark_row(id, occ, fp_net_shr_method("network"), errors, occluded));
    }
  }
  return rows;
}

json section_json(const ReportSection& s) {
  json figures = json::array();
  for (const ReportPlot& p : s.plots) figures.push_back(json::parse(figure_json(p.figure)));
  return figures;
}

const json& box(const json& figure, size_t group, size_t series) {
  return figure["groups"][group]["series"][series]["box"];
}

TEST(PaperFigures, Fig7WithoutOcclusionGivesFpVisTheBoxOfFpAll) {
  const ReportSection s = fig7_section(registrations(), "network");
  ASSERT_TRUE(has_content(s));
  const json f = section_json(s)[0];
  EXPECT_EQ(f["groups"][0]["label"], "0 %");
  EXPECT_EQ(f["groups"][0]["series"][0]["name"], kFpAllMethod);
  EXPECT_EQ(box(f, 0, 0), box(f, 0, 1));  // FP(All) = FP(Vis) at 0 %
  EXPECT_NEAR(box(f, 0, 1)["median"].get<double>() - box(f, 0, 2)["median"].get<double>(), 0.005, 1e-6);
  EXPECT_NEAR(box(f, 1, 0)["median"].get<double>() - box(f, 1, 1)["median"].get<double>(), 0.02, 1e-6);
  EXPECT_NEAR(box(f, 1, 1)["median"].get<double>(), 0.0245, 1e-6);  // 0.020 .. 0.029
  EXPECT_EQ(s.table.rows[0][1], s.table.rows[1][1]);  // the table says so too
  EXPECT_EQ(s.table.header[1], "0 % (10)");
}

TEST(PaperFigures, Fig7CsvReadsBackToTheBoxesItsJsonRecords) {
  const ReportSection s = fig7_section(registrations(), "network");
  const std::vector<ResultRow> csv = parse_results_csv(s.csv, "fig7.csv");
  const json f = section_json(s)[0];
  const std::vector<std::string> methods{kFpAllMethod, kFpVisMethod, shr_method("network")};
  for (size_t g = 0; g < 2; ++g) {
    for (size_t k = 0; k < methods.size(); ++k) {
      std::vector<float> nrme;
      for (const ResultRow& r : csv)
        if (r.method == methods[k] && occlusion_percent(r.occlusion) == (g ? 25 : 0)) nrme.push_back(*r.nrme);
      const BoxStatistics b = box_statistics(nrme);
      EXPECT_NEAR(box(f, g, k)["median"].get<double>(), b.median, 1e-6);
      EXPECT_NEAR(box(f, g, k)["q3"].get<double>(), b.q3, 1e-6);
      EXPECT_EQ(box(f, g, k)["count"], 10);
    }
  }
}

TEST(PaperFigures, Fig6DrawsEachPolicysScorePerSampleAndByLevel) {
  const ReportSection s = fig6_section(registrations(), {"network", "greedy"});
  ASSERT_EQ(s.plots.size(), 2u);
  const json lines = section_json(s)[0];
  ASSERT_EQ(lines["series"].size(), 3u);  // FP(Vis), network, greedy
  EXPECT_EQ(lines["series"][2]["name"], shr_method("greedy"));
  EXPECT_EQ(lines["series"][2]["y"].size(), 10u);  // the 0 % faces
  EXPECT_EQ(lines["title"], "Alignment score per sample, 0 % occluded");
  EXPECT_NEAR(lines["series"][2]["y"][0].get<double>(), 0.28, 1e-6);
  EXPECT_NEAR(box(section_json(s)[1], 1, 1)["median"].get<double>(), 0.26, 1e-6);
}

TEST(PaperFigures, Table2PoolsTheOccludedFpsAndListsThePapersValues) {
  const ReportSection s = table2_section(registrations(), "network");
  ASSERT_GE(s.table.rows.size(), 2u + 3u);
  // FP-net at 25 %: every FP 0.05 off, 2 occluded, every face fails.
  EXPECT_EQ(s.table.rows[0][0], kFpNetMethod);
  EXPECT_EQ(s.table.rows[0][2], "5.00 / 5.00 / 100.0");
  // FP-net+SHR at 25 %: the two occluded FPs 0.01 off, (17 * 0.05 + 2 * 0.01) / 19 = 0.0458.
  EXPECT_EQ(s.table.rows[1][2], "4.58 / 1.00 / 100.0");
  EXPECT_EQ(s.table.rows[1][1], "1.89 / – / 0.0");
  EXPECT_EQ(s.table.rows.back()[0], "paper: FP-Net+SHR (COFW)");
  EXPECT_EQ(s.table.rows.back().back(), "2.36 / 3.97 / 2.96");
  const json nme = section_json(s)[0];
  EXPECT_NEAR(nme["series"][0]["y"][1].get<double>(), 5.0, 1e-4);
  EXPECT_EQ(nme["references"][1]["label"], "paper: FP-Net+SHR");
}

// Faces a method's face detector missed: counted in its cells and as failures over all faces,
// which the failure plot draws.
TEST(PaperFigures, Table2CountsTheFacesNotFoundAsFailuresOverAllFaces) {
  const NotFound missed{{fp_net_shr_method("network"), {{0, 10}}}, {kFpNetMethod, {{25, 5}}}};
  const ReportSection s = table2_section(registrations(), "network", missed);
  EXPECT_EQ(s.table.rows[1][1], "1.89 / – / 0.0 (10 of 20 found; all faces: 50.0)");
  EXPECT_EQ(s.table.rows[0][2], "5.00 / 5.00 / 100.0 (10 of 15 found; all faces: 100.0)");
  EXPECT_EQ(s.table.rows[0][1], "2.00 / – / 0.0") << "no face missed at 0 %: as before";
  const json failures = section_json(s)[2];
  EXPECT_EQ(failures["title"], "Failures (NME > 4 % or not found)");
  EXPECT_NEAR(failures["series"][1]["y"][0].get<double>(), 50.0, 1e-4);
  EXPECT_NEAR(failures["series"][0]["y"][0].get<double>(), 0.0, 1e-4);
}

TEST(PaperFigures, Fig5WithExactRetrievalHasAZeroBoxAndSaysWhenThereIsNone) {
  std::vector<SpInitialisationRow> rows;
  for (int i = 0; i < 6; ++i) rows.push_back({std::to_string(i), 0.09f, {0.0f, 0.01f * (i + 1), 0.0f, 0.02f}});
  const ReportSection s = fig5_section(rows);
  const json f = section_json(s)[0];
  EXPECT_EQ(f["groups"][0]["series"][0]["name"], "retrieval");
  EXPECT_EQ(box(f, 0, 0)["max"], 0.0);
  EXPECT_NEAR(box(f, 0, 1)["median"].get<double>(), 0.035, 1e-6);
  for (SpInitialisationRow& r : rows) r.errors.retrieval.reset();
  const ReportSection without = fig5_section(rows);
  EXPECT_EQ(section_json(without)[0]["groups"][0]["series"].size(), 3u);
  EXPECT_NE(without.description.find("no retrieval"), std::string::npos);
  EXPECT_FALSE(has_content(fig5_section({})));
}

TEST(PaperFigures, LearningCurvesPairTrainingAndValidation) {
  const CsvTable log = parse_csv("epoch,seconds,train_loss,validation_loss,validation_nme\n1,9,3,4,0.1\n2,9,2,3,nan\n", "log");
  const ReportSection s = learning_curve_section(log, "fp_net");
  EXPECT_EQ(s.key, "learning-curve-fp-net");
  EXPECT_EQ(learning_curve_section(log, "policy (3 epochs)").key, "learning-curve-policy-3-epochs");
  ASSERT_EQ(s.plots.size(), 2u);  // loss, nme
  const json loss = section_json(s)[0];
  EXPECT_EQ(loss["series"].size(), 2u);
  EXPECT_EQ(loss["series"][1]["y"][1], 3.0);
  EXPECT_EQ(section_json(s)[1]["series"][0]["x"].size(), 1u);  // the NaN is no point
  EXPECT_EQ(s.table.header, (std::vector<std::string>{"epoch", "train_loss", "validation_loss", "validation_nme"}));
  EXPECT_EQ(s.table.rows[1], (std::vector<std::string>{"2", "2", "3", "nan"}));
  EXPECT_NE(section_markdown(s).find("| epoch |"), std::string::npos);  // the report's index
  EXPECT_EQ(section_markdown(s, {"", "###", true}).find("| epoch |"), std::string::npos);  // the README
  EXPECT_NE(s.csv.find("2,9,2,3,nan"), std::string::npos);
  EXPECT_THROW(learning_curve_section(parse_csv("step,loss\n1,2\n", "log"), "x"), std::runtime_error);
  EXPECT_NE(test::error_message([] { learning_curve_section(parse_csv("epoch,loss\n1,abc\n", "log"), "x"); })
                .find("x, line 2: 'abc' in column 'loss'"),
            std::string::npos);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PaperFigures, ASectionIsWrittenAsCsvJsonPlotsAndTheSameMarkdownTwice) {
  const fs::path dir = fs::path(SHR_TEST_OUTPUT_DIR) / "report_section";
  fs::create_directories(dir);
  const ReportSection s = fig7_section(registrations(), "network");
  const Metadata meta{{"version", "test"}};
  const std::vector<std::string> files = write_section(s, meta, dir.string());
  for (const char* f : {"fig7-nrme.csv", "fig7-nrme.json", "fig7-nrme.png", "fig7-nrme.svg", "fig7-nrme.md"})
    EXPECT_NE(std::find(files.begin(), files.end(), f), files.end()) << f;
  const cv::Mat png = cv::imread((dir / "fig7-nrme.png").string());
  ASSERT_FALSE(png.empty());
  EXPECT_GT(png.cols * png.rows - cv::countNonZero(png.reshape(1) == 255) / 3, png.cols * png.rows / 50);
  const json doc = json::parse(read_text(dir / "fig7-nrme.json"));
  EXPECT_EQ(doc["metadata"]["version"], "test");
  EXPECT_EQ(doc["table"]["rows"].size(), s.table.rows.size());
  const std::string md = read_text(dir / "fig7-nrme.md");
  EXPECT_NE(md.find("![Model registration error](fig7-nrme.png)"), std::string::npos);
  write_section(s, meta, dir.string());
  EXPECT_EQ(read_text(dir / "fig7-nrme.md"), md);
  EXPECT_EQ(index_markdown("R", {s}, meta), index_markdown("R", {s}, meta));
  const std::string readme = section_markdown(s, {"assets/figures/x", "###", true});
  EXPECT_EQ(readme.rfind("### Fig. 7", 0), 0u);
  EXPECT_NE(readme.find("](assets/figures/x/fig7-nrme.png)"), std::string::npos);
  EXPECT_EQ(readme.find("SVG"), std::string::npos);
}

TEST(Markdown, TablesAndMarkedSections) {
  EXPECT_EQ(markdown_table({{"a", "b|c"}, {{"1", "2"}}}), "| a | b\\|c |\n|---|---|\n| 1 | 2 |\n");
  EXPECT_THROW(markdown_table({{"a"}, {{"1", "2"}}}), std::invalid_argument);
  const std::string doc = "intro\n<!-- report: x -->\nold\n<!-- end of report: x -->\nrest\n";
  EXPECT_EQ(replace_marked_section(doc, "x", "new"), "intro\n<!-- report: x -->\nnew\n<!-- end of report: x -->\nrest\n");
  EXPECT_NE(test::error_message([&] { replace_marked_section(doc, "y", "new"); }).find("<!-- report: y -->"),
            std::string::npos);
  EXPECT_THROW(replace_marked_section("<!-- report: x -->\n", "x", ""), std::invalid_argument);
}

TEST(Markdown, RefusesAmbiguousMarkersNamingTheirLines) {
  const auto error = [](const std::string& doc) {
    return test::error_message([&] { replace_marked_section(doc, "t", "new"); });
  };
  const std::string start = "<!-- report: t -->\n", end = "<!-- end of report: t -->\n";
  EXPECT_EQ(error(start + "a\n" + end + "b\n" + start + "c\n" + end),
            "the section 't' is marked twice: '<!-- report: t -->' on lines 1 and 5");
  EXPECT_EQ(error(start + "a\n<!-- report: u -->\nb\n" + end),
            "line 3, '<!-- report: u -->', is a marker inside the section 't' (lines 1 to 5)");
  EXPECT_EQ(error(start + "a\n" + end + "b\n" + end),
            "a stray '<!-- end of report: t -->' on line 5, outside the section 't' (lines 1 to 3)");
  EXPECT_EQ(error(end + start + "a\n" + end),
            "a stray '<!-- end of report: t -->' on line 1, outside the section 't' (lines 2 to 4)");
}

TEST(Markdown, RewritesACrlfDocumentsSectionKeepingItsLineEndings) {
  const std::string doc = "intro\r\n<!-- report: t -->\r\nold\r\n<!-- end of report: t -->\r\nrest\r\n";
  EXPECT_EQ(replace_marked_section(doc, "t", "| a |\n| 1 |"),
            "intro\r\n<!-- report: t -->\r\n| a |\r\n| 1 |\r\n<!-- end of report: t -->\r\nrest\r\n");
}

}  // namespace
}  // namespace shr
