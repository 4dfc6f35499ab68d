#include "shr/learn/feature_layer.h"

#include <gtest/gtest.h>

#include "shr/learn/detector_training.h"
#include "shr/detection/torchscript_detector.h"
#include "dot_faces.h"
#include "test_support.h"

namespace shr {
namespace {

TEST(FeatureLayer, PoseClassesAreFiveYawByThreePitchByThreeRoll) {
  EXPECT_EQ(pose_class(0, 0, 0), 2 * 9 + 1 * 3 + 1) << "frontal: the middle bin of each";
  EXPECT_EQ(pose_class(-80, -20, -20), 0);
  EXPECT_EQ(pose_class(80, 20, 20), kPoseClasses - 1);
  EXPECT_EQ(pose_class(30, 0, 0), 3 * 9 + 1 * 3 + 1) << "yaw 30: the fourth yaw bin";
  EXPECT_EQ(pose_class(15, 10, -10), 3 * 9 + 2 * 3 + 1) << "edges belong to the bin above";
}

TEST(FeatureLayer, FisherCriterionKnownAnswers) {
  // Classes {0, 2} and {4, 6}: means 1 and 5 about 3; between 2*4 + 2*4 = 16, within 4.
  EXPECT_DOUBLE_EQ(fisher_criterion({{0}, {2}, {4}, {6}}, {0, 0, 1, 1}), 4.0);
  // Interleaved classes separate worse; a face left out (-1) does not count.
  EXPECT_LT(fisher_criterion({{0}, {2}, {4}, {6}}, {0, 1, 0, 1}), 1.0);
  EXPECT_DOUBLE_EQ(fisher_criterion({{0}, {2}, {4}, {6}, {100}}, {0, 0, 1, 1, -1}), 4.0);
  EXPECT_EQ(test::error_message([] { fisher_criterion({{0}, {2}}, {3, 3}); }),
            "the LDA criterion needs faces of two pose classes or more");
}

// Faces of two layouts (two "poses"), and an FP-net of shr train-detector.
TEST(FeatureLayer, ChoosesALayerAndSavesItIntoTheNetwork) {
  const auto dir = test::scratch_dir();
  std::vector<Sample> faces;
  for (int i = 0; i < 6; ++i) faces.push_back(test::dot_face(i, 0, i % 2 ? 0.6f : 1.0f));
  DetectorTrainingSettings settings;
  settings.width = 4;
  settings.epochs = 1;
  train_detector(faces, {}, settings, dir.string(), false);
  const std::string description = (dir / "fp_net.json").string();
  const FeatureLayerChoice c = choose_feature_layer(description, faces, {0, 1, 0, 1, 0, 1});
  ASSERT_EQ(c.criterion.size(), 4u);
  for (double j : c.criterion) EXPECT_GT(j, 0.0);
  EXPECT_EQ(c.faces, 6);
  EXPECT_EQ(c.classes, 2);
  for (double j : c.criterion) EXPECT_LE(j, c.criterion[c.chosen]);
  // The saved network now gives the chosen layer: 4 x 4 pooled cells of its channels.
  const int channels[] = {4 * 4, 8 * 4, 4 * 4, 2 * 4};
  EXPECT_EQ(TorchScriptDetector(description).run(faces[0].image).feature.size(), channels[c.chosen] * 16);
  EXPECT_NE(test::error_message([&] { choose_feature_layer((dir / "nfp.json").string(), faces, {}); })
                .find("cannot open the detector description"),
            std::string::npos);
}

}  // namespace
}  // namespace shr
