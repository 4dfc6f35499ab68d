// Bringing one's own FP-net / NFP-net: TorchScript modules the test builds and saves itself,
// loaded through their description files.
#include "shr/detection/torchscript_detector.h"

#include <gtest/gtest.h>
#include <torch/script.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "shr/data/face_detection.h"
#include "shr/data/face_detector.h"
#include "shr/data/face_view.h"
#include "shr/data/ibug_pts.h"
#include "shr/detection/photo_sample.h"
#include "shr/model/landmark_layout.h"
#include "test_support.h"

namespace shr {
namespace {

// A module whose map k is the input's red channel, max-pooled 2x2, times (k + 1): with a
// 160x160 input it gives [1, maps, 80, 80]; with `feature`, it also returns the pooled green
// channel's mean per row as a feature.
void save_module(const std::string& path, int maps, bool feature) {
  torch::jit::Module m("TestNet");
  m.register_buffer("gain", torch::arange(1, maps + 1, torch::kFloat32).view({1, maps, 1, 1}));
  const std::string body = R"(
def forward(self, x):
    red = torch.max_pool2d(x[:, 0:1], [2, 2])
    maps = red * self.gain
)";
  m.define(body + (feature ? R"(    green = torch.max_pool2d(x[:, 1:2], [2, 2])
    return (maps, torch.mean(green, 3))
)"
                           : "    return maps\n"));
  m.save(path);
}

std::string describe(const std::filesystem::path& dir, const std::string& net,
                     const std::string& module, const std::string& extra = "") {
  const std::string path = (dir / (net + ".json")).string();
  test::write_text(path, R"({"format": "shr-detector", "version": 1, "net": ")" + net +
                             R"(", "module": ")" + module +
                             R"(", "input": {"width": 160, "height": 160, "mean": [0.5, 0, 0], "std": [0.5, 1, 1]},
      "output": {"width": 80, "height": 80})" +
                             extra + "}");
  return path;
}

// An image whose red channel is 255 in its left half and 0 in its right.
cv::Mat half_red(int size) {
  cv::Mat image(size, size, CV_8UC3, cv::Scalar(0, 128, 0));
  image(cv::Rect(0, 0, size / 2, size)).setTo(cv::Scalar(255, 128, 0));
  return image;
}

TEST(TorchScriptDetector, RunsAUsersNetworkAsItsDescriptionSays) {
  const auto dir = test::scratch_dir();
  save_module((dir / "fp.pt").string(), kNumFPs, false);
  const TorchScriptDetector fp(describe(dir, "fp", "fp.pt"));
  EXPECT_TRUE(fp.description().fp);
  const DetectorOutput out = fp.run(half_red(320));  // resized to 160 for the network
  ASSERT_EQ(out.maps.count(), kNumFPs);
  EXPECT_EQ(out.maps.size(), cv::Size(80, 80));
  // Normalised red: (1 - 0.5) / 0.5 = 1 on the left, (0 - 0.5) / 0.5 = -1 on the right.
  EXPECT_NEAR(out.maps.maps[0].at<float>(40, 10), 1.0f, 1e-5f);
  EXPECT_NEAR(out.maps.maps[0].at<float>(40, 70), -1.0f, 1e-5f);
  EXPECT_NEAR(out.maps.maps[18].at<float>(40, 10), 19.0f, 1e-4f);
  // The maps cover the 320-pixel crop: map pixel 79 covers image pixels 316-319.
  EXPECT_NEAR(out.maps.to_image({79, 79}).x(), 317.5f, 1e-3f);
  EXPECT_EQ(out.feature.size(), 0);
}

TEST(TorchScriptDetector, ReordersMapsAndReturnsTheFeature) {
  const auto dir = test::scratch_dir();
  save_module((dir / "nfp.pt").string(), kNumNFPs, true);
  // The network gives the NFPs in reverse order.
  std::string order;
  for (int k = kNumNFPs - 1; k >= 0; --k)
    order += std::string(order.empty() ? "" : ", ") + "\"" + std::string(nfp_layout()[k].name) + "\"";
  const std::string extra = R"(, "feature_output": 1)";
  const std::string path = (dir / "nfp.json").string();
  test::write_text(path, R"({"format": "shr-detector", "version": 1, "net": "nfp", "module": "nfp.pt",
      "input": {"width": 160, "height": 160}, "output": {"width": 80, "height": 80, "order": [)" +
                             order + "]}" + extra + "}");
  const TorchScriptDetector nfp(path);
  const DetectorOutput out = nfp.run(half_red(160));
  ASSERT_EQ(out.maps.count(), kNumNFPs);
  // Output map i (gain i + 1) is layout map 20 - i: layout map 0 has the gain 21.
  EXPECT_NEAR(out.maps.maps[0].at<float>(0, 0), 21.0f, 1e-4f);
  EXPECT_NEAR(out.maps.maps[20].at<float>(0, 0), 1.0f, 1e-4f);
  ASSERT_EQ(out.feature.size(), 80);  // the green mean of each pooled row
  EXPECT_NEAR(out.feature[5], 128.0f / 255.0f, 1e-4f);
}

// --flip-test: map k is the mean of the crop's map k and the mirrored crop's map of k's
// mirror image, flipped back. The test module's map k is the red channel times k + 1.
TEST(TorchScriptDetector, AFlipTestAveragesEachMapWithItsMirrorsFlippedBack) {
  const auto dir = test::scratch_dir();
  save_module((dir / "fp.pt").string(), kNumFPs, false);
  const TorchScriptDetector plain(describe(dir, "fp", "fp.pt")), flip(describe(dir, "fp", "fp.pt"), true);
  EXPECT_FALSE(plain.flip_test());
  EXPECT_TRUE(flip.flip_test());
  const DetectorOutput out = flip.run(half_red(160));
  ASSERT_EQ(out.maps.count(), kNumFPs);
  ASSERT_EQ(fp_mirror()[0], 5);  // r_brow_outer <-> l_brow_outer
  ASSERT_EQ(fp_mirror()[13], 13);  // the nose tip is its own mirror
  // The mirrored crop is red on its right; flipped back, red on the left again.
  EXPECT_NEAR(out.maps.maps[0].at<float>(40, 10), 0.5f * (1 + 6), 1e-4f);
  EXPECT_NEAR(out.maps.maps[0].at<float>(40, 70), -0.5f * (1 + 6), 1e-4f);
  EXPECT_NEAR(out.maps.maps[5].at<float>(40, 10), 0.5f * (6 + 1), 1e-4f);
  EXPECT_NEAR(out.maps.maps[13].at<float>(40, 10), 14.0f, 1e-4f);
  // The test module treats every pixel alike, so mirroring the crop and flipping its maps
  // back gives its maps again: a self-mirrored landmark's map is the plain one, also on a
  // crop that is not symmetric (red top left only).
  cv::Mat corner(160, 160, CV_8UC3, cv::Scalar(0, 0, 0));
  corner(cv::Rect(0, 0, 40, 40)).setTo(cv::Scalar(255, 0, 0));
  const DetectorOutput c = flip.run(corner), p = plain.run(corner);
  EXPECT_EQ(cv::norm(c.maps.maps[13], p.maps.maps[13], cv::NORM_INF), 0.0);
  EXPECT_NEAR(c.maps.maps[0].at<float>(5, 5), 3.5f, 1e-4f);
  EXPECT_NEAR(c.maps.maps[0].at<float>(5, 74), -3.5f, 1e-4f);
}

TEST(TorchScriptDetector, ANetworkThatDoesNotMatchItsDescriptionIsAClearError) {
  const auto dir = test::scratch_dir();
  save_module((dir / "nfp_maps.pt").string(), kNumNFPs, false);
  // An NFP-sized network described as an FP-net.
  const TorchScriptDetector wrong(describe(dir, "fp", "nfp_maps.pt"));
  EXPECT_EQ(test::error_message([&] { wrong.run(half_red(160)); }),
            (dir / "fp.json").string() +
                ": the network gives maps of shape [1, 21, 80, 80], its description says [1, 19, 80, 80]");
  const TorchScriptDetector no_feature(describe(dir, "nfp", "nfp_maps.pt", R"(, "feature_output": 1)"));
  EXPECT_NE(test::error_message([&] { no_feature.run(half_red(160)); })
                .find("the network's output 1 is not a tensor"),
            std::string::npos);
  EXPECT_NE(test::error_message([&] { wrong.run(cv::Mat()); }).find("takes an RGB image"),
            std::string::npos);
}

TEST(TorchScriptDetector, BadDescriptionsNameTheProblem) {
  const auto dir = test::scratch_dir();
  EXPECT_EQ(test::error_message([&] { load_detector_description((dir / "none.json").string()); }),
            (dir / "none.json").string() + ": cannot open the detector description");
  const auto bad = [&](const std::string& text) {
    test::write_text(dir / "d.json", text);
    return test::error_message([&] { TorchScriptDetector((dir / "d.json").string()); });
  };
  const std::string head = R"({"format": "shr-detector", "version": 1, )";
  const std::string io = R"("input": {"width": 160, "height": 160}, "output": {"width": 80, "height": 80})";
  EXPECT_NE(bad(R"({"format": "shr-session"})").find("field 'format' is not \"shr-detector\""),
            std::string::npos);
  EXPECT_NE(bad(head + R"("net": "eyes", "module": "m.pt", )" + io + "}").find("field 'net' is not fp or nfp"),
            std::string::npos);
  EXPECT_NE(bad(head + R"("net": "fp", "module": "missing.pt", )" + io + "}").find("missing.pt does not exist"),
            std::string::npos);
  EXPECT_NE(bad(head + R"("net": "fp", "module": "m.pt", "input": {"width": 0, "height": 5}, "output": {"width": 80, "height": 80}})")
                .find("field 'input.width' is 0; it must be 1 to 1024"),
            std::string::npos);
  // A 4096x4096 input ran for minutes on every face: the caps are limits.h's.
  EXPECT_NE(bad(head + R"("net": "fp", "module": "m.pt", "input": {"width": 4096, "height": 4096}, "output": {"width": 80, "height": 80}})")
                .find("field 'input.width' is 4096; it must be 1 to 1024"),
            std::string::npos);
  EXPECT_NE(bad(head + R"("net": "fp", "module": "m.pt", "input": {"width": 160, "height": 160}, "output": {"width": 80, "height": 600}})")
                .find("field 'output.height' is 600; it must be 1 to 512"),
            std::string::npos);
  EXPECT_NE(bad(head + R"("net": "fp", "module": "m.pt", "input": {"width": 9, "height": 9, "std": [1, 0, 1]}, "output": {"width": 80, "height": 80}})")
                .find("field 'input.std' must be positive"),
            std::string::npos);
  EXPECT_NE(bad(head + R"("net": "fp", "module": "m.pt", "input": {"width": 9, "height": 9}, "output": {"width": 8, "height": 8, "order": ["nose_tip"]}})")
                .find("names 1 maps, the layout has 19"),
            std::string::npos);
  EXPECT_NE(bad(head + R"("net": "fp", )" + io + "}").find("d.json: field 'module' is missing"),
            std::string::npos);
  test::write_text(dir / "junk.pt", "not a zip archive");
  EXPECT_NE(bad(head + R"("net": "fp", "module": "junk.pt", )" + io + "}").find("not a TorchScript module"),
            std::string::npos);
}

TEST(FaceDetection, CropBoxesAndBordersKnownAnswers) {
  const cv::Rect2f landmarks = landmark_box_of_face({100, 50, 40, 50});
  EXPECT_NEAR(landmarks.width, 46.5f, 1e-4f) << "0.93 x 50";
  EXPECT_NEAR(landmarks.y + 0.5f * landmarks.height, 82.5f, 1e-4f) << "0.15 x 50 below the centre";
  EXPECT_NEAR(landmarks.x + 0.5f * landmarks.width, 120.0f, 1e-4f);
  const cv::Rect crop = network_crop(cv::Rect2f(100, 50, 40, 50), 1.4f);
  EXPECT_EQ(crop, cv::Rect(85, 40, 70, 70)) << "70 = 1.4 x 50, centred on (120, 75)";
  cv::Mat image(20, 20, CV_8UC3, cv::Scalar(9, 9, 9));
  const cv::Mat out = crop_with_border(image, {-5, 10, 10, 20});
  ASSERT_EQ(out.size(), cv::Size(10, 20));
  EXPECT_EQ(out.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0)) << "left of the image: black";
  EXPECT_EQ(out.at<cv::Vec3b>(5, 7), cv::Vec3b(9, 9, 9));
  EXPECT_EQ(out.at<cv::Vec3b>(15, 7), cv::Vec3b(0, 0, 0)) << "below the image: black";
}

TEST(FaceDetection, NoFaceIsNoneAndAMissingCascadeIsNamed) {
  const cv::Mat blank(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
  EXPECT_TRUE(haar_face_detector()->detect(blank).empty());
  EXPECT_NE(test::error_message([&] { haar_face_detector("/nonexistent/cascade.xml"); })
                .find("/nonexistent/cascade.xml: cannot load the face cascade"),
            std::string::npos);
}

// A real 300-W photo: the box found holds the ground truth's nose tip and spans the eyes.
TEST(FaceDetection, FindsTheFaceOfARealPhoto) {
  const auto dir = std::filesystem::path(SHR_TEST_SHARED_DIR) / "data/300w/afw";
  const auto photo = dir / "1051618982_1.jpg";
  if (!std::filesystem::exists(photo)) GTEST_SKIP() << "../shared/data is not here";
  cv::Mat rgb;
  cv::cvtColor(cv::imread(photo.string()), rgb, cv::COLOR_BGR2RGB);
  const Eigen::Matrix2Xf truth = read_pts((dir / "1051618982_1.pts").string());
  const auto face = largest_face(haar_face_detector()->detect(rgb));
  ASSERT_TRUE(face.has_value());
  const cv::Rect2f box = face->box;
  EXPECT_TRUE(box.contains({truth(0, 30), truth(1, 30)})) << "nose tip (iBUG 30)";
  EXPECT_TRUE(box.contains({truth(0, 36), truth(1, 36)}) && box.contains({truth(0, 45), truth(1, 45)}))
      << "eye corners (iBUG 36, 45)";
}

// The test module saved as NET.pt in `dir`, with its description NET.json.
std::string test_network(const std::filesystem::path& dir, const std::string& net, int maps) {
  save_module((dir / (net + ".pt")).string(), maps, false);
  return describe(dir, net, net + ".pt");
}

// The test module as an FP-net and an NFP-net, in a folder of their own.
struct TestNetworks {
  explicit TestNetworks(bool flip_test = false)
      : dir(test::scratch_dir()),
        fp(test_network(dir, "fp", kNumFPs), flip_test),
        nfp(test_network(dir, "nfp", kNumNFPs), flip_test) {}
  std::filesystem::path dir;
  TorchScriptDetector fp, nfp;
};

TEST(PhotoSample, KeepsThePhotoAndGivesTheCropsMapsInPhotoPixels) {
  const TestNetworks nets;
  const TorchScriptDetector &fp = nets.fp, &nfp = nets.nfp;
  const cv::Mat photo = half_red(400);
  const cv::Rect face(150, 150, 100, 100);
  const Sample s = photo_sample(photo, "p", face, network_crop(face, 1.4f), fp, nfp);
  EXPECT_EQ(s.image.size(), photo.size()) << "the whole photo";
  EXPECT_EQ(s.roi, cv::Rect2f(face)) << "the landmark box in photo pixels";
  ASSERT_TRUE(s.fp_maps && s.nfp_maps);
  EXPECT_EQ(s.fp_maps->count(), kNumFPs);
  EXPECT_EQ(s.nfp_maps->count(), kNumNFPs);
  // The crop spans photo columns 130-269; red ends at column 200, the crop's column 70.
  EXPECT_GT(s.fp_maps->maps[0].at<float>(40, 30), 0.0f);
  EXPECT_LT(s.fp_maps->maps[0].at<float>(40, 50), 0.0f);
  // The maps' transform lands on the photo: the map's origin at the crop's corner.
  const Eigen::Vector2f corner = s.fp_maps->map_to_image * Eigen::Vector3f(-0.5f, -0.5f, 1.0f);
  EXPECT_NEAR(corner.x(), 130.0f, 1.0f);
  EXPECT_NEAR(corner.y(), 130.0f, 1.0f);
  EXPECT_EQ(test::error_message([&] { photo_sample(photo, "p", face, network_crop(face, 1.4f), nfp, fp); }),
            nfp.path() + ": describes an NFP-net, not an FP-net");
}

// A crop turned by a roll (--upright): the networks see the photo turned, and the maps'
// transform, a full affine now, carries the turn back onto the photo.
TEST(PhotoSample, ATurnedCropsMapsLandOnThePhotoTurnedBack) {
  const TestNetworks nets;
  const TorchScriptDetector &fp = nets.fp, &nfp = nets.nfp;
  const cv::Mat photo = half_red(400);
  const cv::Rect face(150, 150, 100, 100), crop = network_crop(face, 1.4f);  // 130-269
  const Sample s = photo_sample(photo, "p", face, crop, fp, nfp, static_cast<float>(M_PI / 2));
  ASSERT_TRUE(s.fp_maps);
  // Turned a quarter clockwise on the photo: the crop's column u runs down the photo, its row
  // v leftwards from column 269, so the photo's red left half (x < 200) is the crop's lower half.
  EXPECT_GT(s.fp_maps->maps[0].at<float>(50, 40), 0.0f);
  EXPECT_LT(s.fp_maps->maps[0].at<float>(30, 40), 0.0f);
  const Eigen::Vector2f corner = s.fp_maps->map_to_image * Eigen::Vector3f(-0.5f, -0.5f, 1.0f);
  EXPECT_NEAR(corner.x(), 270.0f, 1.0f) << "the crop's corner is the square's top right";
  EXPECT_NEAR(corner.y(), 130.0f, 1.0f);
  // A map point and its image point agree with the crop's own transform, to a pixel.
  const Eigen::Matrix<float, 2, 3> to_image = crop_to_image(crop, static_cast<float>(M_PI / 2));
  const float cell = 140.0f / 80.0f;
  const Eigen::Vector2f crop_point((20 + 0.5f) * cell - 0.5f, (60 + 0.5f) * cell - 0.5f);
  const Eigen::Vector2f via_crop = to_image.leftCols<2>() * crop_point + to_image.col(2);
  EXPECT_LT((s.fp_maps->map_to_image * Eigen::Vector3f(20, 60, 1) - via_crop).norm(), 1.0f);
  EXPECT_EQ(nlohmann::json::parse(s.provenance)["maps"]["crop_roll"].get<float>(), static_cast<float>(M_PI / 2));
  EXPECT_FALSE(nlohmann::json::parse(s.provenance)["maps"].contains("flip_test"));
  const TestNetworks flipped(true);
  const Sample f = photo_sample(photo, "p", face, crop, flipped.fp, flipped.nfp);
  EXPECT_TRUE(nlohmann::json::parse(f.provenance)["maps"]["flip_test"].get<bool>());
}

}  // namespace
}  // namespace shr
