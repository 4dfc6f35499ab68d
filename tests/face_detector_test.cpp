// The face detectors: YuNet (the default) finds rendered and real faces, its eyes give the
// face's roll, every detector is made by its name, and a model file that is not the shipped
// YuNet, not ONNX, or not a face detector is refused naming the file. SHA-256 against the
// standard's test vectors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "shr/baselines/face_detectors.h"
#include "shr/common/sha256.h"
#include "shr/data/ibug_pts.h"
#include "shr/data/sample_io.h"
#include "shr/model/landmark_layout.h"
#include "synthetic_faces.h"
#include "test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;

TEST(Sha256, MatchesTheStandardsTestVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // 56 bytes: the length no longer fits the first padded block.
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

std::string written(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A valid ONNX model (opset 13) of one Identity node, x [1, 3, h, w] to y: ONNX that OpenCV
// loads, with none of YuNet's outputs. Protobuf's wire format, written out.
std::string identity_onnx() {
  const auto varint = [](uint64_t n) {
    std::string out;
    do {
      out += static_cast<char>((n & 0x7F) | (n > 0x7F ? 0x80 : 0));
      n >>= 7;
    } while (n);
    return out;
  };
  const auto field = [&](int number, const std::string& payload) {
    return varint(static_cast<uint64_t>(number) << 3 | 2) + varint(payload.size()) + payload;
  };
  const auto integer = [&](int number, uint64_t v) { return varint(static_cast<uint64_t>(number) << 3) + varint(v); };
  const std::string dims = field(1, integer(1, 1)) + field(1, integer(1, 3)) + field(1, field(2, "h")) +
                           field(1, field(2, "w"));
  const std::string tensor = field(1, integer(1, 1) + field(2, dims));
  const auto value_info = [&](const std::string& name) { return field(1, name) + field(2, tensor); };
  const std::string node = field(1, "x") + field(2, "y") + field(3, "identity") + field(4, "Identity");
  const std::string graph = field(1, node) + field(2, "identity") + field(11, value_info("x")) + field(12, value_info("y"));
  return integer(1, 7) + field(2, "shr-studio tests") + field(7, graph) + field(8, field(1, "") + integer(2, 13));
}

std::string load_error(const std::string& path) {
  return test::error_message([&] { yunet_face_detector(path); });
}

TEST(YuNet, AModelThatIsNotTheShippedYuNetIsRefusedNamingTheFile) {
  const fs::path dir = test::scratch_dir();
  const std::string shipped = default_yunet_model();
  ASSERT_TRUE(fs::exists(shipped)) << shipped;
  EXPECT_NO_THROW(yunet_face_detector(shipped));
  const std::string bytes = file_bytes(shipped);
  // Not ONNX; cut short; ONNX without YuNet's outputs; missing; a folder.
  for (const std::string& bad : {written(dir / "text.onnx", "not a model\n"),
                                 written(dir / "cut.onnx", bytes.substr(0, bytes.size() / 2)),
                                 written(dir / "identity.onnx", identity_onnx())}) {
    const std::string e = load_error(bad);
    EXPECT_NE(e.find(bad + ": not a YuNet face detector OpenCV can run"), std::string::npos) << e;
  }
  EXPECT_NE(load_error((dir / "none.onnx").string()).find("none.onnx: cannot read"), std::string::npos);
  EXPECT_NE(load_error(dir.string()).find("not a regular file"), std::string::npos);
  // A copy beside a SHA256SUMS that records another digest: damaged, or another file.
  fs::create_directories(dir / "sums");
  const std::string copy = written(dir / "sums" / "yunet.onnx", bytes);
  written(dir / "sums" / "SHA256SUMS", std::string(64, '0') + "  yunet.onnx\n");
  EXPECT_NE(load_error(copy).find(copy + ": its sha256 is not the one SHA256SUMS"), std::string::npos);
  written(dir / "sums" / "SHA256SUMS", sha256_hex(bytes) + "  yunet.onnx\n");
  EXPECT_NO_THROW(yunet_face_detector(copy));
}

TEST(FaceDetectors, EachIsMadeByItsNameAndAnUnknownNameListsThem) {
  EXPECT_EQ(make_face_detector("yunet")->name(), "yunet");
  EXPECT_EQ(make_face_detector("haar")->name(), "haar");
  const std::string e = test::error_message([] { make_face_detector("mtcnn"); });
  EXPECT_NE(e.find("--face-detector mtcnn: not a face detector (yunet, haar, dlib-hog, or a YuNet FILE.onnx)"),
            std::string::npos)
      << e;
  EXPECT_NE(test::error_message([] { make_face_detector("haar", "/nonexistent/cascade.xml"); })
                .find("/nonexistent/cascade.xml: cannot load the face cascade"),
            std::string::npos);
  const cv::Mat grey(240, 320, CV_8UC3, cv::Scalar::all(90));
  EXPECT_TRUE(make_face_detector("yunet")->detect(grey).empty());
  EXPECT_THROW(make_face_detector("yunet")->detect(cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
}

TEST(FaceRoll, IsTheAngleOfTheEyeLine) {
  FaceDetection f;
  EXPECT_EQ(face_roll(f), 0.0f) << "no points, no roll";
  f.points = {{100, 100}, {150, 100 + 50 * std::tan(0.3f)}};
  EXPECT_NEAR(face_roll(f), 0.3f, 1e-5f);
}

class YuNetOnRenderedFaces : public test::SyntheticFaces {};

// Faces of the synthetic world at roll 0 and 30 degrees are found where their landmarks are.
// (Their eyes, shaded but not drawn, place YuNet's eye points within ~8 degrees only: the
// roll is tested on a photo.)
TEST_F(YuNetOnRenderedFaces, FindsUprightAndRolledFaces) {
  const std::unique_ptr<FaceDetector> yunet = yunet_face_detector();
  for (const float roll : {0.0f, 30.0f}) {
    SynthConfig c;
    c.occlusion_levels = {0};
    c.pose.fixed = Eigen::Vector3f(0, 0, roll);
    const Sample s = synthesize(*model_, "default", c, 5, 0);
    const std::vector<FaceDetection> faces = yunet->detect(s.image);
    ASSERT_EQ(faces.size(), 1u) << "roll " << roll;
    EXPECT_TRUE(box_finds_face(faces[0].box, landmark_roi(s.truth->fps, s.truth->nfps))) << "roll " << roll;
    EXPECT_GT(faces[0].score, YuNetSettings{}.score_threshold);
  }
}

// A 300-W photo turned by +-30 degrees about its face: YuNet's eyes give the turned eye line
// of the truth within 10 degrees (measured: within 2 unturned and at -30, 9 off at +30; eye
// points that far off are why the networks' crop is not turned by default).
TEST(YuNet, TheRollOfATurnedPhotoIsItsEyeLines) {
  const fs::path pts = fs::path(SHR_TEST_SHARED_DIR) / "data/300w/afw/1051618982_1.pts";
  if (!fs::exists(pts)) GTEST_SKIP() << "../shared/data is not here";
  const Sample s = read_dataset_entry(pts.string());
  const auto fp = [&](const char* name) -> Eigen::Vector2f {
    for (int k = 0; k < kNumFPs; ++k)
      if (std::string(fp_layout()[k].name) == name) return s.truth->fps.col(k);
    throw std::logic_error(name);
  };
  const std::unique_ptr<FaceDetector> yunet = yunet_face_detector();
  const cv::Rect2f box = landmark_roi(s.truth->fps, s.truth->nfps);
  for (const double turn : {-30.0, 0.0, 30.0}) {
    const cv::Mat m = cv::getRotationMatrix2D((box.tl() + box.br()) / 2, -turn, 1.0);  // counter-clockwise positive
    cv::Mat turned;
    cv::warpAffine(s.image, turned, m, s.image.size());
    const auto to_turned = [&](const Eigen::Vector2f& p) {
      return Eigen::Vector2f(m.at<double>(0, 0) * p.x() + m.at<double>(0, 1) * p.y() + m.at<double>(0, 2),
                             m.at<double>(1, 0) * p.x() + m.at<double>(1, 1) * p.y() + m.at<double>(1, 2));
    };
    const Eigen::Vector2f eyes = to_turned(fp("l_eye_centre")) - to_turned(fp("r_eye_centre"));
    const std::optional<FaceDetection> face = largest_face(yunet->detect(turned));
    ASSERT_TRUE(face) << turn;
    EXPECT_NEAR(face_roll(*face), std::atan2(eyes.y(), eyes.x()), 10 * M_PI / 180) << turn;
  }
}

// Real photos of 300-W: the annotated face is found, and its landmark box by YuNet's offsets
// lies on the true one.
TEST(YuNet, FindsTheAnnotatedFaceOfRealPhotos) {
  const fs::path dir = fs::path(SHR_TEST_SHARED_DIR) / "data/300w/afw";
  if (!fs::exists(dir)) GTEST_SKIP() << "../shared/data is not here";
  const std::unique_ptr<FaceDetector> yunet = yunet_face_detector();
  for (const char* name : {"1051618982_1", "111076519_1", "1130084326_2"}) {
    const Sample s = read_dataset_entry((dir / (std::string(name) + ".pts")).string());
    const cv::Rect2f truth = landmark_roi(s.truth->fps, s.truth->nfps);
    std::vector<cv::Rect2f> boxes;
    for (const FaceDetection& f : yunet->detect(s.image)) boxes.push_back(f.box);
    const auto face = matching_face(boxes, kYuNetOffsets, truth);
    ASSERT_TRUE(face) << name;
    EXPECT_GT(box_iou(landmark_box_of_face(*face, kYuNetOffsets), truth), 0.6f) << name;
  }
}

// A small face in a big photo: a 300-W face shrunk to 40 pixels on a 3000-pixel canvas is 8.5
// pixels at the first pass's 640, too small for YuNet; the second pass (1,600: 21 pixels)
// finds it, where it is.
TEST(YuNet, TheSecondPassFindsASmallFaceInABigPhoto) {
  const fs::path pts = fs::path(SHR_TEST_SHARED_DIR) / "data/300w/afw/1051618982_1.pts";
  if (!fs::exists(pts)) GTEST_SKIP() << "../shared/data is not here";
  const Sample s = read_dataset_entry(pts.string());
  const cv::Rect2f box = landmark_roi(s.truth->fps, s.truth->nfps);
  const cv::Rect face = network_crop(box, 1.6f) & cv::Rect(0, 0, s.image.cols, s.image.rows);
  const int side = 40 * face.width / static_cast<int>(box.width);  // the landmark box at ~40 px
  cv::Mat small, canvas(3000, 3000, CV_8UC3, cv::Scalar::all(120));
  cv::resize(s.image(face), small, cv::Size(side, side * face.height / face.width), 0, 0, cv::INTER_AREA);
  const cv::Rect at(2100, 900, small.cols, small.rows);
  small.copyTo(canvas(at));
  YuNetSettings one_pass;
  one_pass.second_pass_side = one_pass.input_side;
  EXPECT_TRUE(yunet_face_detector(default_yunet_model(), one_pass)->detect(canvas).empty()) << "too small at 640";
  const std::vector<FaceDetection> found = yunet_face_detector()->detect(canvas);
  ASSERT_EQ(found.size(), 1u);
  const cv::Point2f centre = (found[0].box.tl() + found[0].box.br()) * 0.5f;
  EXPECT_TRUE(cv::Rect2f(at).contains(centre));
  EXPECT_GT(found[0].box.width, 25.0f) << "in the photo's pixels";
}

}  // namespace
}  // namespace shr
