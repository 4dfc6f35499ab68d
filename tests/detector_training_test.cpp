#include "shr/learn/detector_training.h"

#include <gtest/gtest.h>

#include <fstream>

#include "shr/detection/torchscript_detector.h"
#include "dot_faces.h"
#include "ranks.h"
#include "test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;

std::vector<Sample> dot_faces(int n) {
  std::vector<Sample> out;
  for (int i = 0; i < n; ++i) out.push_back(test::dot_face(i, static_cast<float>(i % 3) * 4 - 4));
  return out;
}

DetectorTrainingSettings tiny(bool fp, int epochs) {
  DetectorTrainingSettings s;
  s.fp = fp;
  s.width = 4;
  s.epochs = epochs;
  s.batch = 4;
  s.threads = 2;
  s.augmentation.rotation = s.augmentation.scale = s.augmentation.translation = 0;
  s.augmentation.mirror = false;
  s.augmentation.colour = s.augmentation.occlusion_probability = 0;
  return s;
}

// The maps a written network gives for one face, through the description (as shr maps runs it).
cv::Mat first_map(const std::string& dir, bool fp, const Sample& face) {
  const TorchScriptDetector net(dir + "/" + detector_stem(fp) + ".json");
  return net.run(face.image).maps.maps.front();
}

TEST(DetectorTraining, LearnsWhereTheLandmarksAreAndExportsANetworkShrMapsRuns) {
  const auto dir = test::scratch_dir().string();
  const std::vector<Sample> faces = dot_faces(4);
  DetectorTrainingSettings settings = tiny(true, 12);
  settings.batch = 1;
  settings.width = 8;
  const std::vector<DetectorEpoch> h = train_detector(faces, faces, settings, dir, false);
  ASSERT_EQ(h.size(), 12u);
  // 48 steps on four faces: the loss falls to well under half, the maxima move onto the dots
  // (measured: 804 -> 337, NME 0.29 -> 0.18).
  EXPECT_LT(h.back().train_loss, 0.6 * h.front().train_loss);
  EXPECT_LT(h.back().validation_nme, 0.75 * h.front().validation_nme)
      << "from " << h.front().validation_nme << " to " << h.back().validation_nme;

  const TorchScriptDetector net(dir + "/fp_net.json");
  EXPECT_TRUE(net.description().fp);
  EXPECT_EQ(net.description().input, cv::Size(160, 160));
  const DetectorOutput out = net.run(faces[0].image);
  ASSERT_EQ(out.maps.count(), kNumFPs);
  EXPECT_EQ(out.maps.size(), cv::Size(80, 80));
  EXPECT_EQ(out.feature.size(), 8 * 8 * 16) << "the bottleneck (8 x width channels), pooled to 4x4";
  double lo, hi;
  cv::minMaxLoc(out.maps.maps[0], &lo, &hi);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  std::ifstream csv(dir + "/training.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "epoch,train_loss,validation_loss,validation_nme,seconds");
}

TEST(DetectorTraining, SameSeedSameNetworkAndResumingContinuesTheSameRun) {
  const auto root = test::scratch_dir();
  const std::vector<Sample> faces = dot_faces(4);
  const std::string once = (root / "once").string(), again = (root / "again").string(),
                    resumed = (root / "resumed").string();
  train_detector(faces, {}, tiny(false, 2), once, false);
  train_detector(faces, {}, tiny(false, 2), again, false);
  EXPECT_EQ(cv::norm(first_map(once, false, faces[0]), first_map(again, false, faces[0]), cv::NORM_INF), 0.0);

  train_detector(faces, {}, tiny(false, 1), resumed, false);
  EXPECT_GT(cv::norm(first_map(once, false, faces[0]), first_map(resumed, false, faces[0]), cv::NORM_INF), 0.0)
      << "one epoch is not two";
  const std::vector<DetectorEpoch> h = train_detector(faces, {}, tiny(false, 2), resumed, true);
  EXPECT_EQ(h.size(), 2u);
  EXPECT_EQ(cv::norm(first_map(once, false, faces[0]), first_map(resumed, false, faces[0]), cv::NORM_INF), 0.0);

  DetectorTrainingSettings other = tiny(false, 3);
  other.sigma = 2.5f;
  EXPECT_NE(test::error_message([&] { train_detector(faces, {}, other, resumed, true); })
                .find("the checkpoint was made with other settings"),
            std::string::npos);
  EXPECT_NE(test::error_message([&] { train_detector(faces, {}, tiny(false, 2), (root / "none").string(), true); })
                .find("no checkpoint to resume from"),
            std::string::npos);
}

// 2 ranks, 2 faces each of every batch of 4: the same figures on both, rank 0's folder alone
// written, and a run like one process's on the same batches. Batch normalisation sees each
// rank's 2 faces, so not the same: measured within 2e-7 (training loss) and 4e-4 (validation
// loss, in which the running statistics count) of one process's on these faces without
// augmentation. (With augmentation, whose faces differ more, 5% and, in the first epochs
// while the running statistics are far behind, up to 70% on the validation loss.)
TEST(DetectorTraining, TwoRanksTrainAsOneProcessDoesAndRank0AloneWrites) {
  const auto root = test::scratch_dir();
  const std::vector<Sample> faces = dot_faces(8);
  DetectorTrainingSettings settings = tiny(true, 4);
  const std::vector<DetectorEpoch> one = train_detector(faces, faces, settings, (root / "one").string(), false);
  settings.threads = 1;
  std::vector<std::vector<DetectorEpoch>> ranks(2);
  test::run_ranks(2, [&](const ProcessGroup& group) {
    const std::string dir = (root / ("rank" + std::to_string(group.rank()))).string();
    ranks[group.rank()] = train_detector(faces, faces, settings, dir, false, {}, &group);
  });
  ASSERT_EQ(ranks[0].size(), one.size());
  ASSERT_EQ(ranks[1].size(), one.size());
  for (size_t e = 0; e < one.size(); ++e) {
    EXPECT_EQ(ranks[0][e].train_loss, ranks[1][e].train_loss) << e;
    EXPECT_EQ(ranks[0][e].validation_nme, ranks[1][e].validation_nme) << e;
    EXPECT_NEAR(ranks[0][e].train_loss, one[e].train_loss, 1e-5 * one[e].train_loss) << e;
    EXPECT_NEAR(ranks[0][e].validation_loss, one[e].validation_loss, 2e-3 * one[e].validation_loss) << e;
  }
  EXPECT_LT(ranks[0].back().train_loss, 0.9 * ranks[0].front().train_loss);  // it learns
  EXPECT_TRUE(fs::exists(root / "rank0" / "fp_net.json"));
  EXPECT_TRUE(fs::exists(root / "rank0" / "checkpoint" / "state.json"));
  EXPECT_FALSE(fs::exists(root / "rank1"));
}

TEST(DetectorTraining, RefusesFacesWithoutLandmarks) {
  std::vector<Sample> faces = dot_faces(2);
  faces[1].truth.reset();
  EXPECT_EQ(test::error_message([&] { train_detector(faces, {}, tiny(true, 1), test::scratch_dir().string(), false); }),
            "sample dots_1: a face view needs its ground-truth landmarks");
  EXPECT_EQ(test::error_message([&] { train_detector({}, {}, tiny(true, 1), test::scratch_dir().string(), false); }),
            "no training faces");
}

TEST(DetectorTraining, ValidationSplitKeepsAPhotosFacesTogether) {
  EXPECT_EQ(in_validation_split("123456_1", 0.3f), in_validation_split("123456_2", 0.3f));
  int held = 0;
  for (int i = 0; i < 2000; ++i) {
    const std::string id = std::to_string(1000 + 7 * i) + "_1";
    held += in_validation_split(id, 0.15f);
    EXPECT_FALSE(in_validation_split(id, 0.0f));
    EXPECT_TRUE(in_validation_split(id, 1.0f));
  }
  EXPECT_NEAR(held / 2000.0, 0.15, 0.03);
}

}  // namespace
}  // namespace shr
