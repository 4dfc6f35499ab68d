// The JSON formats of shr_learn read through the shared reader (see json_formats_test.cpp):
// the detector description and the two training checkpoints, each as its writer wrote it,
// then with a value of the wrong type and a missing field.
#include <gtest/gtest.h>

#include "dot_faces.h"
#include "json_edit.h"
#include "shr/learn/detector_training.h"
#include "shr/learn/policy_training.h"
#include "shr/detection/torchscript_detector.h"
#include "test_support.h"

namespace shr {
namespace {

using nlohmann::json;

DetectorTrainingSettings one_epoch(int epochs = 1) {
  DetectorTrainingSettings s;
  s.width = 4;
  s.epochs = epochs;
  s.threads = 2;
  return s;
}

std::vector<Sample> faces() { return {test::dot_face(0, 0), test::dot_face(1, 4)}; }

// One epoch of a tiny FP-net: its description and its checkpoint, written once for the suite.
class LearnJsonFormats : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = std::string(SHR_TEST_OUTPUT_DIR) + "/LearnJsonFormats";
    std::filesystem::remove_all(out_);
    train_detector(faces(), {}, one_epoch(), out_, false);
  }
  static std::string out_;
};
std::string LearnJsonFormats::out_;

TEST_F(LearnJsonFormats, DetectorDescription) {
  const std::string path = out_ + "/fp_net.json";
  const DetectorDescription d = load_detector_description(path);
  EXPECT_TRUE(d.fp);
  EXPECT_EQ(d.feature_output, 1);
  const auto read = [](const std::string& p) { load_detector_description(p); };
  EXPECT_EQ(test::error_after_edit(path, [](json& j) { j["input"]["mean"][1] = "x"; }, read),
            path + ": field 'input.mean[1]' is a string, not a number");
  EXPECT_EQ(test::error_after_edit(path, [](json& j) { j["output"].erase("height"); }, read),
            path + ": field 'output.height' is missing");
  EXPECT_EQ(test::error_after_edit(
                path, [](json& j) { j["output"]["order"][3] = j["output"]["order"][2]; }, read),
            path + ": field 'output.order[3]' is 'r_brow_inner': not a landmark of the fp layout, "
                   "or one named before");
  EXPECT_EQ(test::error_after_edit(path, [](json& j) { j["version"] = 2; }, read),
            path + ": field 'version' is 2; this build reads versions 1 to 1");
}

TEST_F(LearnJsonFormats, DetectorCheckpoint) {
  const std::string path = out_ + "/checkpoint/state.json";
  const auto resume = [&](const std::string&) {
    train_detector(faces(), {}, one_epoch(2), out_, true);
  };
  EXPECT_EQ(test::error_after_edit(path, [](json& j) { j["history"][0][1] = "low"; }, resume),
            path + ": field 'history[0][1]' is a string, not a number");
  EXPECT_EQ(test::error_after_edit(path, [](json& j) { j.erase("epoch"); }, resume),
            path + ": field 'epoch' is missing");
  EXPECT_EQ(test::error_after_edit(path, [](json& j) { j["history"][0].erase(0); }, resume),
            path + ": field 'history[0]' has 4 elements, not 5");
}

TEST(LearnJsonFormatsPolicy, PolicyCheckpoint) {
  PolicySet set;
  set.sp_fps = default_sp_fps();
  for (uint64_t j = 0; j < set.sp_fps.size(); ++j)
    set.networks.push_back(PolicyNetworkWeights::initial({}, 11 + j));
  PolicyTrainer trainer(set, {}, {});
  const std::string dir = (test::scratch_dir() / "checkpoint").string();
  trainer.save_checkpoint(dir);
  trainer.load_checkpoint(dir);
  EXPECT_EQ(trainer.epochs_done(), 0);
  const std::string path = dir + "/state.json";
  const auto read = [&](const std::string&) { trainer.load_checkpoint(dir); };
  EXPECT_EQ(test::error_after_edit(path, [](json& j) { j["epochs_done"] = "one"; }, read),
            path + ": field 'epochs_done' is a string, not a number");
  EXPECT_EQ(test::error_after_edit(path, [](json& j) { j.erase("epochs_done"); }, read),
            path + ": field 'epochs_done' is missing");
  EXPECT_EQ(test::error_after_edit(path, [](json& j) { j["format"] = "shr-policy"; }, read),
            path + ": field 'format' is not \"shr-policy-checkpoint\" (it is \"shr-policy\")");
}

}  // namespace
}  // namespace shr
