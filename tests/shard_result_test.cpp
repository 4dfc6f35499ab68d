#include "shr/evaluation/shard_result.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "test_support.h"

namespace shr {
namespace {

// An id that falls in `shard` (shard.h), as each of a shard's samples does.
std::string id_in(const Shard& shard, int entry) {
  for (int k = 0;; ++k) {
    const std::string id = "id" + std::to_string(entry) + "-" + std::to_string(k);
    if (in_shard(id, shard)) return id;
  }
}

// A sample's figures as register gives them with the policy "network": every FP one decision,
// a row per method.
SampleFigures figures(const std::string& id, float score) {
  SampleFigures f;
  f.occlusion = 0.1f;
  f.score = {score, score + 0.1f, score + 0.2f};
  f.error = {0.03f, std::nullopt, 0.01f};
  f.fallback = true;
  f.visibility.emplace().fill({0, 0, 0, 1});
  (*f.visibility)[4] = {0, 0, 1, 0};
  LandmarkErrors& l = f.landmarks.emplace();
  l.fp_net = Eigen::VectorXf::LinSpaced(kNumFPs, 0.01f, 0.19f);
  l.shr = {Eigen::VectorXf::Constant(kNumFPs, 1 / 3.0f)};
  l.occluded[2] = true;
  l.box_from = "truth", l.crop_from_truth = true;
  for (const std::string& method : {std::string(kFpAllMethod), std::string(kFpVisMethod), shr_method("network"),
                                    std::string(kFpNetMethod), fp_net_shr_method("network")}) {
    ResultRow r;
    r.id = id, r.occlusion = 0.1f, r.method = method, r.s = 1 / 3.0f, r.yaw = -12.345678f;
    r.visibility_errors = 2, r.occluded_fps = 1, r.failure = false;
    f.results.push_back(r);
  }
  return f;
}

ShardResult shard(int index, int count, std::vector<int> entries, int listing = 4) {
  ShardResult r;
  r.shard = {index, count};
  r.metadata = {{"tool", "shr-studio 1"}, {"command", "shr register d --shard " + shard_text(r.shard)}, {"seed", "4"}};
  r.policies = {"network"}, r.crop = "detector", r.entries = listing, r.listing_hash = "00000000000000ab";
  for (int e : entries) {
    ShardSample s;
    s.entry = e;
    if (e == 3) s.error = "d/3.json: no image";
    else s.figures = figures(id_in(r.shard, e), 0.1f * e);
    r.samples.push_back(s);
  }
  return r;
}

TEST(ShardResult, ReadsBackEveryNumberExactly) {
  const ShardResult back = parse_shard_result(shard_result_json(shard(1, 2, {1, 3})), "s.json");
  EXPECT_EQ(shard_text(back.shard), "1/2");
  EXPECT_EQ(back.metadata, shard(1, 2, {}).metadata);  // in order
  EXPECT_EQ(back.policies, std::vector<std::string>{"network"});
  EXPECT_EQ(back.entries, 4);
  ASSERT_EQ(back.samples.size(), 2u);
  EXPECT_EQ(back.samples[1].entry, 3);
  EXPECT_FALSE(back.samples[1].figures);
  EXPECT_EQ(back.samples[1].error, "d/3.json: no image");
  const SampleFigures& f = *back.samples[0].figures;
  const SampleFigures want = figures(id_in({1, 2}, 1), 0.1f);
  EXPECT_EQ(f.score, want.score);  // exactly: the merge must give one run's digits
  EXPECT_EQ(f.error, want.error);
  EXPECT_TRUE(f.fallback);
  EXPECT_EQ((*f.visibility)[4].false_negative, 1);
  EXPECT_EQ(f.landmarks->fp_net, want.landmarks->fp_net);
  EXPECT_EQ(f.landmarks->shr[0], want.landmarks->shr[0]);
  EXPECT_EQ(f.landmarks->dlib.size(), 0);
  EXPECT_TRUE(f.landmarks->occluded[2]);
  EXPECT_EQ(f.landmarks->box_from, "truth");
  ASSERT_EQ(f.results.size(), 5u);
  EXPECT_EQ(f.results[0].s, 1 / 3.0f);
  EXPECT_EQ(f.results[0].yaw, -12.345678f);
  EXPECT_EQ(f.results[0].visibility_errors, 2);
  EXPECT_EQ(f.results[0].failure, false);
  EXPECT_FALSE(f.results[0].nrme);
}

// A face the detector did not find keeps its level, apart from the samples that failed; dlib's
// misses and its errors on the detector's box come back.
TEST(ShardResult, KeepsTheFacesNotFoundAndDlibsMisses) {
  ShardResult r = shard(0, 2, {2, 3});
  r.samples[0].figures.reset(), r.samples[0].not_found = 0.25f;
  ShardSample dlib;
  dlib.entry = 0;
  dlib.figures = figures(id_in(r.shard, 0), 0.1f);
  dlib.figures->landmarks->dlib_missed = true;
  dlib.figures->landmarks->dlib_on_detector = Eigen::VectorXf::Constant(kNumFPs, 0.125f);
  ResultRow row = dlib.figures->results.back();
  row.method = kDlibOnDetectorMethod;
  dlib.figures->results.push_back(row);
  r.samples.insert(r.samples.begin(), dlib);
  const ShardResult back = parse_shard_result(shard_result_json(r), "s.json");
  ASSERT_EQ(back.samples.size(), 3u);
  EXPECT_TRUE(back.samples[0].figures->landmarks->dlib_missed);
  EXPECT_EQ(back.samples[0].figures->landmarks->dlib_on_detector, dlib.figures->landmarks->dlib_on_detector);
  EXPECT_EQ(back.samples[1].not_found, 0.25f);
  EXPECT_FALSE(back.samples[1].figures);
  EXPECT_TRUE(back.samples[1].error.empty()) << "not found is not a failure to register";
  EXPECT_FALSE(back.samples[2].not_found);
  EXPECT_EQ(back.samples[2].error, "d/3.json: no image");
}

// The document of shard(0, 2, {0}) with `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = shard_result_json(shard(0, 2, {0}));
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ShardResult, RefusesAMalformedFileNamingTheField) {
  const auto error = [](const std::string& text) { return test::error_message([&] { parse_shard_result(text, "s.json"); }); };
  EXPECT_EQ(error(edited("\"shr-shard\"", "\"shr-results\"")),
            "s.json: field 'format' is not \"shr-shard\" (it is \"shr-results\")");
  EXPECT_EQ(error(edited("\"0/2\"", "\"2/2\"")), "s.json: field 'shard' is '2/2': the shards of 2 are 0/2 to 1/2");
  EXPECT_EQ(error(edited("\"entry\": 0", "\"entry\": 4")), "s.json: field 'samples[0].entry' is 4; it must be 0 to 3");
  EXPECT_EQ(error(edited("\"fallback\": true", "\"fallback\": 1")),
            "s.json: field 'samples[0].figures.fallback' is a number, not a boolean");
  EXPECT_EQ(error(edited("\"policies\": [\n  \"network\"\n ]", "\"policies\": []")),
            "s.json: field 'policies' is empty (a run has at least one policy)");
  EXPECT_NE(error(edited("\"score\"", "\"scores\"")).find("field 'samples[0].figures.score' is missing"), std::string::npos);
}

// The error of reading shard(0, 2, {0}) changed by `edit`.
std::string refusal(const std::function<void(SampleFigures&)>& edit) {
  ShardResult r = shard(0, 2, {0});
  edit(*r.samples[0].figures);
  return test::error_message([&] { parse_shard_result(shard_result_json(r), "s.json"); });
}

TEST(ShardResult, RefusesFiguresNoRunGives) {
  const std::string at = "s.json: field 'samples[0].figures.";
  EXPECT_EQ(refusal([](SampleFigures& f) { f.results[2].nme = -5; }), at + "rows[2].nme' is -5.0; it must be 0 or more");
  EXPECT_EQ(refusal([](SampleFigures& f) { f.error[0] = -1; }), at + "error[0]' is -1.0; it must be 0 or more");
  EXPECT_EQ(refusal([](SampleFigures& f) { f.landmarks->fp_net[3] = -1; }),
            at + "landmarks.fp_net[3]' is -1.0; it must be 0 or more");
  EXPECT_EQ(refusal([](SampleFigures& f) { f.occlusion = 7; }), at + "occlusion' is 7.0; it must be 0 to 1");
  EXPECT_EQ(refusal([](SampleFigures& f) { f.results[1].occlusion = -0.5f; }),
            at + "rows[1].occlusion' is -0.5; it must be 0 to 1");
  EXPECT_EQ(refusal([](SampleFigures& f) { (*f.visibility)[4].true_positive = 1000000000; }),
            at + "visibility[4][0]' is 1000000000; it must be 0 to 1");
  EXPECT_EQ(refusal([](SampleFigures& f) { (*f.visibility)[4].false_negative = 0; }),
            at + "visibility[4]' is not one decision (one count 1, the others 0)");
  EXPECT_EQ(refusal([](SampleFigures& f) { f.results[0].visibility_errors = -1; }),
            at + "rows[0].visibility_errors' is -1; it must be 0 to 19");
}

TEST(ShardResult, RefusesRowsThatAreNotOnePerMethodOfOneSampleOfTheShard) {
  const std::string at = "s.json: field 'samples[0].figures.rows";
  const std::string methods = "(FP(All), FP(Vis), FP(Vis)+SHR network, FP-net, FP-net+SHR network)";
  EXPECT_EQ(refusal([](SampleFigures& f) { f.results.clear(); }),
            at + "' has 0 rows, not one per method of the run " + methods);
  EXPECT_EQ(refusal([](SampleFigures& f) {
              const ResultRow row = f.results[0];
              f.results.resize(100000, row);
            }),
            at + "' has 100000 rows, not one per method of the run " + methods);
  EXPECT_EQ(refusal([](SampleFigures& f) { f.results[1].method = "magic"; }),
            at + "[1].method' is 'magic', not a method of the run " + methods);
  EXPECT_EQ(refusal([](SampleFigures& f) { f.results[1].method = kFpAllMethod; }), at + "[1].method' is 'FP(All)' again");
  EXPECT_EQ(refusal([](SampleFigures& f) { f.results[3].id = "other"; }),
            at + "[3].id' is 'other', not the sample's '" + id_in({0, 2}, 0) + "'");
  const std::string elsewhere = id_in({1, 2}, 0);
  EXPECT_EQ(refusal([&](SampleFigures& f) {
              for (ResultRow& r : f.results) r.id = elsewhere;
            }),
            at + "[0].id' is '" + elsewhere + "', a sample of another shard than 0/2 (shard.h: by its id's FNV-1a)");
}

TEST(MergeShards, PutsTheSamplesInTheListingsOrder) {
  const MergedShards m = merge_shards({shard(1, 2, {1, 3}), shard(0, 2, {0, 2})}, {"b.json", "a.json"});
  ASSERT_EQ(m.samples.size(), 4u);
  for (int e = 0; e < 4; ++e) EXPECT_EQ(m.samples[e].entry, e);
  EXPECT_EQ(sample_rows(m.samples).size(), 15u);  // 5 rows each, entry 3 was not registered
  EXPECT_EQ(sample_rows(m.samples)[10].id, id_in({0, 2}, 2));
  EXPECT_EQ(m.metadata, shard(1, 2, {}).metadata);
}

TEST(MergeShards, RefusesShardsThatAreNotOneRunsEachOnce) {
  const auto error = [](const std::vector<ShardResult>& s) {
    std::vector<std::string> files;
    for (size_t i = 0; i < s.size(); ++i) files.push_back("s" + std::to_string(i) + ".json");
    return test::error_message([&] { merge_shards(s, files); });
  };
  EXPECT_EQ(error({shard(0, 2, {0, 2})}), "shard 1/2 is missing (1 of the 2 shards of s0.json's run given)");
  EXPECT_EQ(error({shard(0, 2, {0, 2}), shard(0, 2, {0, 2})}), "s1.json: shard 0/2 again (s0.json is it too)");
  EXPECT_EQ(error({shard(0, 2, {0, 2}), shard(1, 3, {1, 3})}),
            "s1.json: not a shard of the run of s0.json: shard 1/3, of 2 shards there");
  ShardResult seed = shard(1, 2, {1, 3});
  seed.metadata[2].second = "5";
  EXPECT_EQ(error({shard(0, 2, {0, 2}), seed}),
            "s1.json: not a shard of the run of s0.json: its setting 'seed' is '5', not '4'");
  EXPECT_EQ(error({shard(0, 2, {0, 2}), shard(1, 2, {1, 3}, 5)}),
            "s1.json: not a shard of the run of s0.json: another listing of the dataset (5 entries, hash "
            "00000000000000ab; there 4, 00000000000000ab)");
  EXPECT_EQ(error({shard(0, 2, {0, 2}), shard(1, 2, {1, 2})}), "s1.json: entry 2 of the listing is in s0.json too");
  EXPECT_EQ(error({shard(0, 2, {0, 2}), shard(1, 2, {1})}), "entry 3 of the listing is in none of the shards (s0.json's run)");
}

// The tables take dlib's column from the first face: a face without it would fail them, naming no file.
TEST(MergeShards, RefusesDlibOnSomeFacesOfARunOnly) {
  ShardResult dlib = shard(1, 2, {1, 3});
  SampleFigures& f = *dlib.samples[0].figures;
  f.landmarks->dlib = Eigen::VectorXf::Constant(kNumFPs, 0.05f);
  ResultRow row = f.results[0];
  row.method = kDlibMethod;
  f.results.push_back(row);
  const ShardResult back = parse_shard_result(shard_result_json(dlib), "s1.json");  // one shard reads well
  EXPECT_EQ(test::error_message([&] { merge_shards({shard(0, 2, {0, 2}), back}, {"s0.json", "s1.json"}); }),
            "s1.json: entry 1 has dlib's errors, entry 0 (s0.json) has no dlib errors: not one run's faces");
}

}  // namespace
}  // namespace shr
