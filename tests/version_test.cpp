// The tool's version and commit (shr/common/version.h), and the "tool" entry that every file
// with a provenance records (shr/common/tool_provenance.h).
#include "shr/common/version.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "shr/common/tool_provenance.h"
#include "shr/data/sample_io.h"
#include "shr/registration/policy_network.h"
#include "shr/synthetic/synthetic_world.h"
#include "test_support.h"

namespace shr {
namespace {

using nlohmann::json;

// The version as the top-level CMakeLists.txt states it, read from the file itself.
std::string project_version() {
  std::ifstream in(std::string(SHR_TEST_GOLDEN_DIR) + "/../../CMakeLists.txt");
  std::stringstream text;
  text << in.rdbuf();
  std::smatch m;
  const std::string s = text.str();
  return std::regex_search(s, m, std::regex(R"(project\([^)]*VERSION ([0-9.]+))")) ? m[1].str() : "";
}

TEST(Version, IsTheProjectVersion) {
  ASSERT_FALSE(project_version().empty()) << "CMakeLists.txt states no project version";
  EXPECT_EQ(shr_version(), project_version());
}

TEST(Version, CommitIsADescriptionOrUnknown) {
  const std::string commit = shr_commit();
  // git describe --always --dirty: a hash, or TAG-N-gHASH, and "-dirty" with local changes.
  EXPECT_TRUE(commit == "unknown" ||
              std::regex_match(commit, std::regex(R"(([\w.-]+-[0-9]+-g)?[0-9a-f]{7,40}(-dirty)?)")))
      << commit;
}

TEST(Version, StringNamesToolVersionAndCommit) {
  const std::string s = shr_version_string();
  EXPECT_EQ(s.rfind("shr-studio " + project_version(), 0), 0u) << s;
  if (std::string(shr_commit()) != "unknown") {
    EXPECT_NE(s.find(std::string("(commit ") + shr_commit() + ")"), std::string::npos) << s;
  }
}

void expect_this_tool(const json& tool) {
  EXPECT_EQ(tool.at("name"), "shr-studio");
  EXPECT_EQ(tool.at("version"), project_version());
  EXPECT_EQ(tool.at("commit"), shr_commit());
}

TEST(ToolProvenance, IsAddedBesideWhatTheProvenanceSays) {
  const json p = with_tool_provenance({{"seed", 5}, {"tool", "an older writer"}});
  EXPECT_EQ(p.at("seed"), 5);
  expect_this_tool(p.at("tool"));
  expect_this_tool(with_tool_provenance(json()).at("tool"));
  const json text = with_tool_provenance("made by hand");
  EXPECT_EQ(text.at("note"), "made by hand");
  expect_this_tool(text.at("tool"));
}

TEST(ToolProvenance, ASynthesizedSampleWrittenAndReadBackHasIt) {
  const auto model = test::default_model();
  if (!model) GTEST_SKIP() << "the default model (npm package) is not available here";
  SynthConfig c;
  c.image = {96, 96};
  c.maps = {24, 24};
  const Sample s = synthesize(*model, "default", c, 5, 3);
  ASSERT_EQ(json::parse(s.provenance).count("tool"), 0u) << "the generator's own provenance";
  const auto dir = test::scratch_dir();
  const json back = json::parse(read_sample(write_sample(dir.string(), s)).provenance);
  EXPECT_EQ(back.at("seed"), 5) << "the generator's entries stay";
  expect_this_tool(back.at("tool"));
}

TEST(ToolProvenance, AnOldSampleWithoutItStillReads) {
  const auto dir = test::scratch_dir();
  Sample s;
  s.id = "old";
  s.image = cv::Mat(8, 8, CV_8UC3, cv::Scalar(10, 20, 30));
  s.roi = {1, 1, 6, 6};
  const std::string path = write_sample(dir.string(), s);
  json doc = json::parse(std::ifstream(path));
  doc.erase("provenance");
  std::ofstream(path) << doc.dump();
  const Sample back = read_sample(path);
  EXPECT_EQ(back.id, "old");
  EXPECT_TRUE(back.provenance.empty());
}

TEST(ToolProvenance, APolicySetRecordsIt) {
  PolicySet set;
  set.sp_fps = {6, 11, 18};
  for (uint64_t k = 0; k < 3; ++k) set.networks.push_back(PolicyNetworkWeights::initial({}, k));
  set.provenance = R"({"trained_by": "test"})";
  const auto dir = test::scratch_dir();
  save_policy_set((dir / "p.json").string(), set);
  const json back = json::parse(load_policy_set((dir / "p.json").string()).provenance);
  EXPECT_EQ(back.at("trained_by"), "test");
  expect_this_tool(back.at("tool"));
}

}  // namespace
}  // namespace shr
