#include "shr/evaluation/results.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "short_registration.h"
#include "shr/evaluation/metrics.h"

namespace shr {
namespace {

using ResultRows = test::ShortRegistration;

ResultRow hypothesis(const std::string& id, float occlusion, const std::string& method, float s, float nrme) {
  ResultRow r;
  r.id = id, r.occlusion = occlusion, r.method = method;
  r.s = s, r.s1 = s / 2, r.s2 = 0, r.s3 = 1, r.nrme = nrme, r.nme = nrme / 2;
  r.yaw = 30, r.pitch = -5, r.roll = 2, r.visibility_errors = 1, r.time_ms = 12.5f;
  return r;
}

TEST(Results, CsvReadsBackWhatWasWritten) {
  std::vector<ResultRow> rows{hypothesis("a, \"quoted\"", 0.04f, kFpVisMethod, 0.3f, 0.02f),
                              landmark_row("b", 0.25f, kFpNetMethod, Eigen::VectorXf::Constant(19, 0.05f),
                                           {true, true})};
  rows[0].fallback = true;
  const std::vector<ResultRow> back = parse_results_csv(results_csv(rows), "test");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].id, rows[0].id);
  EXPECT_EQ(back[0].method, kFpVisMethod);
  EXPECT_FLOAT_EQ(*back[0].s, 0.3f);
  EXPECT_FLOAT_EQ(*back[0].nrme, 0.02f);
  EXPECT_FLOAT_EQ(*back[0].time_ms, 12.5f);
  EXPECT_EQ(*back[0].visibility_errors, 1);
  EXPECT_TRUE(back[0].fallback);
  EXPECT_FALSE(back[0].failure);
  EXPECT_FLOAT_EQ(back[1].occlusion, 0.25f);
  EXPECT_FALSE(back[1].s);
  EXPECT_TRUE(*back[1].failure);  // 0.05 > 0.04
  EXPECT_EQ(back[1].occluded_fps, 2);
  EXPECT_FLOAT_EQ(*back[1].occluded_nme, 0.05f);
}

TEST(Results, MalformedCsvIsAnErrorNamingTheFileAndLine) {
  const std::string header = results_csv({});
  EXPECT_NE(test::error_message([&] { parse_results_csv("id,method\nx,y\n", "r.csv"); }).find("r.csv: no column 'occlusion'"),
            std::string::npos);
  std::string bad = results_csv({hypothesis("a", 0, kFpAllMethod, 0.3f, 0.02f)});
  bad.replace(bad.find("0.3"), 3, "abc");
  EXPECT_NE(test::error_message([&] { parse_results_csv(bad, "r.csv"); }).find("r.csv, line 2: 'abc' in column 's'"),
            std::string::npos);
  EXPECT_THROW(parse_results_csv("", "r.csv"), std::runtime_error);
}

TEST(Results, LandmarkRowsPoolTheOccludedFpsAndCallFailuresAboveFourPercent) {
  Eigen::VectorXf e = Eigen::VectorXf::Constant(19, 0.01f);
  std::array<bool, kNumFPs> occluded{};
  e[3] = 0.2f, occluded[3] = true;
  e[7] = 0.1f, occluded[7] = true;
  const ResultRow r = landmark_row("x", 0.09f, kDlibMethod, e, occluded);
  EXPECT_FLOAT_EQ(*r.nme, (17 * 0.01f + 0.3f) / 19);
  EXPECT_FLOAT_EQ(*r.occluded_nme, 0.15f);
  EXPECT_EQ(r.occluded_fps, 2);
  EXPECT_FALSE(*r.failure);  // 0.0247
  EXPECT_THROW(landmark_row("x", 0, kDlibMethod, Eigen::VectorXf(5), occluded), std::invalid_argument);
}

TEST(Results, JsonSummaryAgreesWithTheRows) {
  std::vector<ResultRow> rows;
  for (int i = 0; i < 5; ++i) {
    rows.push_back(hypothesis(std::to_string(i), 0.04f, kFpVisMethod, 0.2f + 0.01f * i, 0.01f * (i + 1)));
    rows.push_back(hypothesis(std::to_string(i), 0.25f, kFpVisMethod, 0.3f, 0.05f));
  }
  const auto doc = nlohmann::json::parse(results_json(rows, {{"version", "test"}, {"seed", "7"}}));
  EXPECT_EQ(doc["format"], "shr-results");
  EXPECT_EQ(doc["metadata"]["seed"], "7");
  ASSERT_EQ(doc["rows"].size(), rows.size());
  ASSERT_EQ(doc["summary"].size(), 3u);  // 4 %, 25 %, all
  const auto& at4 = doc["summary"][0];
  EXPECT_EQ(at4["occlusion"], "4 %");
  EXPECT_EQ(at4["count"], 5);
  EXPECT_NEAR(at4["nrme"]["mean"].get<double>(), 0.03, 1e-6);  // 0.01 .. 0.05
  EXPECT_NEAR(at4["nrme"]["median"].get<double>(), 0.03, 1e-6);
  EXPECT_NEAR(at4["s"]["q1"].get<double>(), 0.21, 1e-6);
  EXPECT_EQ(doc["summary"][2]["occlusion"], "all");
  EXPECT_EQ(doc["summary"][2]["count"], 10);
  // Each row as the CSV has it.
  const std::vector<ResultRow> csv = parse_results_csv(results_csv(rows), "csv");
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(doc["rows"][i]["id"], csv[i].id);
    EXPECT_NEAR(doc["rows"][i]["nrme"].get<double>(), *csv[i].nrme, 1e-6);
  }
}

TEST_F(ResultRows, ARegistrationGivesItsBaselinesOnceAndOneSetOfRowsPerPolicy) {
  const Evaluation e = evaluate(sample_, *model_, trace_);
  const std::vector<ResultRow> first = result_rows(sample_, trace_, e, "greedy", true, 3.5f);
  std::vector<std::string> methods;
  for (const ResultRow& r : first) methods.push_back(r.method);
  EXPECT_EQ(methods, (std::vector<std::string>{kFpAllMethod, kFpVisMethod, "FP(Vis)+SHR greedy",
                                               kFpNetMethod, "FP-net+SHR greedy"}));
  EXPECT_FLOAT_EQ(*first[2].s, trace_.best.score.s);
  EXPECT_FLOAT_EQ(*first[2].nrme, *e.best.nrme);
  EXPECT_FLOAT_EQ(*first[2].time_ms, 3.5f);
  EXPECT_FLOAT_EQ(*first[3].nme, e.fp_net_errors.mean());
  EXPECT_FLOAT_EQ(*first[1].yaw, trace_.fp_vis.pose.angles()[0]);
  EXPECT_EQ(occlusion_percent(first[0].occlusion), occlusion_percent(e.occlusion));
  EXPECT_EQ(result_rows(sample_, trace_, e, "random", false).size(), 2u);
}

}  // namespace
}  // namespace shr
