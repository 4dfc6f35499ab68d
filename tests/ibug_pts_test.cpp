#include "shr/data/ibug_pts.h"

#include <gtest/gtest.h>

#include <fstream>

#include "shr/data/sample_io.h"
#include "test_support.h"

namespace shr {
namespace {

std::string pts_body(float offset = 0) {
  std::string s;
  for (int i = 0; i < 68; ++i)
    s += std::to_string(10.0f + i + offset) + " " + std::to_string(100.0f + 2 * i) + "\n";
  return s;
}

TEST(IbugPts, ReadsFilesWithAndWithoutTheHeader) {
  const auto dir = test::scratch_dir();
  test::write_text(dir / "with.pts", "version: 1\nn_points:  68\n{\n" + pts_body() + "}\n");
  test::write_text(dir / "without.pts", pts_body());
  for (const char* name : {"with.pts", "without.pts"}) {
    const Eigen::Matrix2Xf p = read_pts((dir / name).string());
    ASSERT_EQ(p.cols(), 68);
    EXPECT_FLOAT_EQ(p(0, 0), 9.0f);     // 1-based to 0-based pixel centres
    EXPECT_FLOAT_EQ(p(1, 67), 233.0f);  // 100 + 2 * 67 - 1
  }
}

TEST(IbugPts, MapsToTheFpAndNfpLayouts) {
  Eigen::Matrix2Xf ibug(2, 68);
  for (int i = 0; i < 68; ++i) ibug.col(i) << static_cast<float>(i + 1), 0.0f;  // x = 1-based index
  const Eigen::Matrix2Xf fps = fps_from_ibug68(ibug), nfps = nfps_from_ibug68(ibug);
  EXPECT_FLOAT_EQ(fps(0, 0), 18.0f);
  EXPECT_FLOAT_EQ(fps(0, 7), (38 + 39 + 41 + 42) / 4.0f);  // eye centre
  EXPECT_FLOAT_EQ(fps(0, 16), (63 + 67) / 2.0f);           // mouth centre
  EXPECT_FLOAT_EQ(fps(0, kChinFp), 9.0f);
  EXPECT_FLOAT_EQ(nfps(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(nfps(0, 20), 31.0f);
}

TEST(IbugPts, MalformedFilesNameTheLine) {
  const auto dir = test::scratch_dir();
  const auto error = [&](const std::string& name, const std::string& text) {
    test::write_text(dir / name, text);
    return test::error_message([&] { read_pts((dir / name).string()); });
  };
  EXPECT_NE(error("few.pts", "1 2\n3 4\n").find("2 points, expected the 68"), std::string::npos);
  EXPECT_NE(error("bad.pts", "version: 1\nn_points: 68\n{\n1 2\nx y\n")
                .find("bad.pts:5: expected two numbers"),
            std::string::npos);
  EXPECT_NE(
      error("count.pts", "n_points: 67\n" + pts_body()).find("n_points says 67, the file has 68"),
      std::string::npos);
  EXPECT_NE(error("nan.pts", "nan 3\n" + pts_body()).find("expected two numbers"),
            std::string::npos);
}

// FP-net+SHR's 19 FPs go out as .pts files too: n_points says 19, and the 68-point reader
// refuses them by name.
TEST(IbugPts, NineteenPointsRoundTrip) {
  const auto dir = test::scratch_dir();
  Eigen::Matrix2Xf fps(2, kNumFPs);
  for (int k = 0; k < kNumFPs; ++k) fps.col(k) << 10.25f + 7 * k, 300.5f - 3.125f * k;
  const std::string path = (dir / "a.fps.pts").string();
  write_pts(path, fps);
  std::ifstream in(path);
  std::string version, points;
  std::getline(in, version), std::getline(in, points);
  EXPECT_EQ(version, "version: 1");
  EXPECT_EQ(points, "n_points:  19");
  std::string first;
  std::getline(in, first), std::getline(in, first);
  EXPECT_EQ(first, "11.250 301.500") << "1-based";
  EXPECT_LT((read_pts(path, kNumFPs) - fps).cwiseAbs().maxCoeff(), 1e-3f);
  EXPECT_NE(test::error_message([&] { read_pts(path); }).find("a.fps.pts: 19 points, expected the 68"),
            std::string::npos);
  EXPECT_NE(test::error_message([&] { write_pts(path, Eigen::Matrix2Xf(2, 0)); }).find("a.fps.pts"),
            std::string::npos);
}

TEST(IbugPts, ReadsTheShared300wData) {
  const std::filesystem::path afw = std::filesystem::path(SHR_TEST_SHARED_DIR) / "data/300w/afw";
  if (!std::filesystem::exists(afw)) GTEST_SKIP() << afw << " is not available here";
  const std::vector<std::string> entries = list_dataset(afw.string());
  EXPECT_EQ(entries.size(), 337u);
  const Sample s = read_dataset_entry(entries.front());
  EXPECT_EQ(s.image.size(), cv::Size(256, 256));
  ASSERT_TRUE(s.truth.has_value());
  EXPECT_FALSE(s.truth->pose.has_value());
  EXPECT_FALSE(s.truth->fp_visibility.has_value());
  // The crops are 1.6 times the landmarks' box, centred: the box's larger side is 160 px.
  const Eigen::Matrix2Xf ibug = read_pts(entries.front());
  const cv::Rect2f box = bounding_box(ibug);
  EXPECT_NEAR(std::max(box.width, box.height), 256.0f / 1.6f, 2.0f);
  EXPECT_NEAR(box.x + 0.5f * box.width, 127.5f, 2.0f);
  // The subject's right eye is in the image's left half.
  EXPECT_LT(s.truth->fps(0, 7), s.truth->fps(0, 10));
}

}  // namespace
}  // namespace shr
