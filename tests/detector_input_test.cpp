// Dataset entries with ground truth through the shipped networks: cropped around the face
// detector's face that matches the annotation (the provenance says so), not found where it
// finds none (no true box stands in), and with --crop truth exactly as before (the oracle
// crop).
#include "detector_input.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "shr/data/sample_io.h"
#include "shr/detection/photo_sample.h"
#include "test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;

// A grey photo (no face for any detector) and its .pts: 68 points on an ellipse.
std::string faceless_entry() {
  const fs::path dir = test::scratch_dir();
  cv::imwrite((dir / "grey.png").string(), cv::Mat(200, 200, CV_8UC3, cv::Scalar(90, 90, 90)));
  std::ofstream pts(dir / "grey.pts");
  pts << "version: 1\nn_points: 68\n{\n";
  for (int i = 0; i < 68; ++i)
    pts << 100 + 40 * std::cos(i * 0.0924) << " " << 100 + 50 * std::sin(i * 0.0924) << "\n";
  pts << "}\n";
  return (dir / "grey.pts").string();
}

nlohmann::json provenance(const Sample& s) { return nlohmann::json::parse(s.provenance); }

cv::Rect truth_crop(const Sample& s) { return network_crop(landmark_roi(s.truth->fps, s.truth->nfps)); }

TEST(DetectorInput, CropTruthIsTheOldOracleCrop) {
  const std::string entry = faceless_entry();
  app::DetectorOptions o;
  o.crop = "truth";
  app::DetectorContext context(o);
  const Sample s = context.read(entry);
  EXPECT_EQ(box_from(s), "truth");
  EXPECT_EQ(provenance(s)["crop_rule"], "TRUE LANDMARKS (oracle)");
  Sample old = read_dataset_entry(entry);  // what `read` did before: the true landmarks' crop
  detect_maps(old, truth_crop(old), context.fp(), context.nfp());
  EXPECT_EQ(provenance(s)["maps"]["crop"], provenance(old)["maps"]["crop"]);
  ASSERT_TRUE(s.fp_maps && old.fp_maps);
  EXPECT_EQ(cv::norm(s.fp_maps->maps[3], old.fp_maps->maps[3], cv::NORM_INF), 0.0);
}

// The face detector finds no face: the entry is not found (named, with its occluded share for
// the tables), and no map is made from the true box.
TEST(DetectorInput, AFaceTheDetectorMissesIsNotFound) {
  const std::string entry = faceless_entry();
  app::DetectorContext context{app::DetectorOptions{}};
  try {
    context.read(entry);
    FAIL() << "a grey photo has no face";
  } catch (const NoFaceFound& e) {
    EXPECT_NE(std::string(e.what()).find(entry + ": no face found (yunet found 0 faces"), std::string::npos) << e.what();
    ASSERT_TRUE(e.occlusion);
    EXPECT_EQ(*e.occlusion, 0.0f);
    EXPECT_FALSE(e.image.empty()) << "the viewer shows it for a box by hand";
  }
  // A box by hand still gives it maps.
  const Sample s = context.read(entry, cv::Rect2f(60, 50, 80, 100));
  EXPECT_EQ(box_from(s), "given");
  EXPECT_TRUE(s.fp_maps);
}

// A real 300-W photo: YuNet's face is used, near the truth but not the truth's box; the
// provenance names the detector and lists its faces.
TEST(DetectorInput, ARealPhotoIsCroppedAroundTheDetectedFace) {
  const fs::path pts = fs::path(SHR_TEST_SHARED_DIR) / "data/300w/afw/1051618982_1.pts";
  if (!fs::exists(pts)) GTEST_SKIP() << "../shared/data is not here";
  app::DetectorContext context{app::DetectorOptions{}};
  const Sample s = context.read(pts.string());
  ASSERT_EQ(box_from(s), "detected");
  EXPECT_EQ(provenance(s)["face_detector"], "yunet");
  ASSERT_GE(provenance(s)["faces"].size(), 1u);
  EXPECT_EQ(provenance(s)["faces"][0]["points"].size(), 5u);
  const auto b = provenance(s)["landmark_box"].get<std::vector<float>>();
  const cv::Rect2f truth = landmark_roi(s.truth->fps, s.truth->nfps);
  EXPECT_GE(box_iou(cv::Rect2f(b[0], b[1], b[2], b[3]), truth), kMatchingIou);
  EXPECT_NE(provenance(s)["maps"]["crop"], nlohmann::json::array({truth_crop(s).x, truth_crop(s).y,
                                                                  truth_crop(s).width, truth_crop(s).height}));
}

// Two 300-W photos side by side: a photo of two faces gives a sample each (ids STEM_face0,
// STEM_face1), each with maps around its own face; --face picks one, and one it does not have
// is named.
TEST(DetectorInput, APhotoOfTwoFacesGivesASampleEach) {
  const fs::path afw = fs::path(SHR_TEST_SHARED_DIR) / "data/300w/afw";
  if (!fs::exists(afw)) GTEST_SKIP() << "../shared/data is not here";
  cv::Mat left = cv::imread((afw / "1051618982_1.jpg").string()), right = cv::imread((afw / "111076519_1.jpg").string());
  cv::resize(right, right, cv::Size(right.cols * left.rows / right.rows, left.rows));
  cv::Mat both;
  cv::hconcat(left, right, both);
  const std::string photo = (test::scratch_dir() / "two.png").string();
  cv::imwrite(photo, both);
  app::DetectorContext context{app::DetectorOptions{}};
  const std::vector<Sample> faces = context.read_every_face(photo);
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_EQ(faces[0].id, "two_face0");
  EXPECT_EQ(faces[1].id, "two_face1");
  std::vector<float> centres;
  for (const Sample& s : faces) {
    EXPECT_TRUE(s.fp_maps && s.nfp_maps);
    EXPECT_EQ(provenance(s)["faces"].size(), 2u);
    EXPECT_EQ(detected_landmark_boxes(s).size(), 2u) << "the viewer draws both";
    centres.push_back(face_box(s).x + face_box(s).width / 2);
  }
  EXPECT_NE(centres[0] < left.cols, centres[1] < left.cols) << "one face on each side";
  app::DetectorOptions second;
  second.face = 1;
  EXPECT_EQ(face_box(app::DetectorContext(second).read(photo)), face_box(faces[1]));
  second.face = 2;
  EXPECT_NE(test::error_message([&] { app::DetectorContext(second).read(photo); })
                .find(photo + ": --face 2: yunet found 2 faces (0 to 1)"),
            std::string::npos);
}

}  // namespace
}  // namespace shr
