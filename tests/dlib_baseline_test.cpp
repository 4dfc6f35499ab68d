// The dlib baseline as its users run it: dlib's own face detector's box, chosen by the
// annotation, into its 68-point predictor. Needs libdlib-data's predictor and ../shared's 300-W
// photos for the real-photo checks; they skip without them.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "shr/baselines/dlib_baseline.h"
#include "shr/baselines/dlib_face_detector.h"
#include "shr/baselines/dlib_landmarks.h"
#include "shr/data/ibug_pts.h"
#include "shr/data/sample_io.h"

namespace shr {
namespace {

namespace fs = std::filesystem;

cv::Rect2f box_of(const Eigen::Matrix2Xf& points) {
  const Eigen::Vector2f lo = points.rowwise().minCoeff(), hi = points.rowwise().maxCoeff();
  return {lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y()};
}

// A face dlib's detector misses is not found for dlib: no box, and no landmarks from a box it
// would never have given (before, the true box stood in: an oracle).
TEST(DlibFaceDetector, AMissIsNotFound) {
  const cv::Mat blank(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
  EXPECT_TRUE(detect_dlib_faces(blank).empty());
  EXPECT_FALSE(dlib_face_of_annotation(blank, cv::Rect2f(100, 60, 80, 80)));
  EXPECT_THROW(detect_dlib_faces(cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
  Sample s;
  s.id = "grey";
  s.image = blank;
  s.truth.emplace();
  s.truth->fps = Eigen::Matrix2Xf::Constant(2, kNumFPs, 120);
  s.truth->fps.row(0).setLinSpaced(100, 180);
  s.truth->nfps = Eigen::Matrix2Xf::Constant(2, kNumNFPs, 140);
  s.truth->nfps.row(1).setLinSpaced(60, 140);
  if (!fs::exists(default_dlib_predictor())) GTEST_SKIP() << default_dlib_predictor() << " is not here";
  const DlibShapePredictor dlib;
  EXPECT_FALSE(dlib_baseline(s, dlib).fps) << "dlib finds no face in grey";
  EXPECT_TRUE(dlib_baseline(s, dlib, true).fps) << "the oracle's box is given";
}

// A real 300-W photo: dlib finds the annotated face, its box mapped by kDlibOffsets lies on the
// true landmark box, and the predictor from that box lands near the truth.
TEST(DlibFaceDetector, FindsTheAnnotatedFaceOfARealPhoto) {
  const fs::path dir = fs::path(SHR_TEST_SHARED_DIR) / "data/300w/afw";
  const fs::path photo = dir / "1051618982_1.jpg";
  if (!fs::exists(photo)) GTEST_SKIP() << "../shared/data is not here";
  cv::Mat rgb;
  cv::cvtColor(cv::imread(photo.string()), rgb, cv::COLOR_BGR2RGB);
  const Eigen::Matrix2Xf truth = read_pts((dir / "1051618982_1.pts").string());
  const cv::Rect2f truth_box = box_of(truth);
  const std::optional<cv::Rect2f> face = dlib_face_of_annotation(rgb, truth_box);
  ASSERT_TRUE(face);
  EXPECT_GT(box_iou(landmark_box_of_face(*face, kDlibOffsets), truth_box), 0.6f);
  if (!fs::exists(default_dlib_predictor())) GTEST_SKIP() << default_dlib_predictor() << " is not here";
  const Eigen::Matrix2Xf points = DlibShapePredictor().predict(rgb, *face);
  const float nme = (points - truth).colwise().norm().mean() / std::sqrt(truth_box.area());
  EXPECT_LT(nme, 0.05f) << "its training data: dlib should be close";
}

// The comparison's run of it on a 300-W entry: dlib's own box, or the oracle's true box; its 19
// FPs near the truth either way. A sample without landmarks has no box to give.
TEST(DlibBaseline, GivesNineteenFpsOfAnAnnotatedSample) {
  const fs::path pts = fs::path(SHR_TEST_SHARED_DIR) / "data/300w/afw/1051618982_1.pts";
  if (!fs::exists(pts) || !fs::exists(default_dlib_predictor())) GTEST_SKIP() << "no 300-W data or predictor";
  Sample s = read_dataset_entry(pts.string());
  const DlibShapePredictor dlib;
  for (const bool oracle : {false, true}) {
    const DlibBaseline b = dlib_baseline(s, dlib, oracle);
    ASSERT_TRUE(b.fps) << "dlib finds this face";
    ASSERT_EQ(b.fps->cols(), 19);
    EXPECT_EQ(b.box_from_truth, oracle);
    EXPECT_LT((*b.fps - s.truth->fps).colwise().norm().mean() / s.omega(), 0.05f);
  }
  s.truth.reset();
  EXPECT_THROW(dlib_baseline(s, dlib), std::invalid_argument);
}

}  // namespace
}  // namespace shr
