// Face boxes against landmark boxes: the offsets' known answers, and the choice of the face an
// annotation belongs to among a detector's faces.
#include "shr/data/face_detection.h"

#include <gtest/gtest.h>

namespace shr {
namespace {

void expect_box(const cv::Rect2f& got, const cv::Rect2f& want) {
  EXPECT_NEAR(got.x, want.x, 1e-4f);
  EXPECT_NEAR(got.y, want.y, 1e-4f);
  EXPECT_NEAR(got.width, want.width, 1e-4f);
  EXPECT_NEAR(got.height, want.height, 1e-4f);
}

TEST(FaceBoxOffsets, KnownOffsetsOnAKnownBoxGiveAKnownBox) {
  const FaceBoxOffsets o{0.8f, 0.1f};
  // Landmark side sqrt(90 x 40) = 60, so the face's side is 60 / 0.8 = 75, its centre (145, 120)
  // raised by 0.1 x 75.
  const cv::Rect2f face = face_box_of_landmarks({100, 100, 90, 40}, o);
  expect_box(face, {107.5f, 75.0f, 75.0f, 75.0f});
  expect_box(landmark_box_of_face(face, o), {115.0f, 90.0f, 60.0f, 60.0f});
}

TEST(FaceBoxOffsets, MeasuredAsTheMediansOfThePairs) {
  const FaceBoxOffsets o{0.9f, 0.12f};
  std::vector<std::pair<cv::Rect2f, cv::Rect2f>> pairs;
  for (float side : {50.0f, 80.0f, 200.0f}) {
    const cv::Rect2f landmarks(side, 2 * side, side, side);
    pairs.emplace_back(face_box_of_landmarks(landmarks, o), landmarks);
  }
  pairs.emplace_back(cv::Rect2f(0, 0, 10, 10), cv::Rect2f(500, 500, 90, 90));  // a bad box
  const FaceBoxOffsets m = measure_face_box_offsets(pairs);
  EXPECT_NEAR(m.side, o.side, 1e-5f);
  EXPECT_NEAR(m.drop, o.drop, 1e-5f);
  EXPECT_THROW(measure_face_box_offsets({}), std::invalid_argument);
}

TEST(MatchingFace, TheAnnotatedFaceIsChosenByOverlapNotSize) {
  const cv::Rect2f truth(300, 120, 60, 60);
  const cv::Rect2f big = face_box_of_landmarks({40, 40, 200, 200}, kCascadeOffsets);
  const cv::Rect2f small = face_box_of_landmarks({305, 118, 58, 62}, kCascadeOffsets);
  const auto chosen = matching_face({big, small}, kCascadeOffsets, truth);
  ASSERT_TRUE(chosen.has_value());
  expect_box(*chosen, small);
  EXPECT_FALSE(matching_face({big}, kCascadeOffsets, truth).has_value()) << "another face: a miss";
  EXPECT_FALSE(matching_face({}, kCascadeOffsets, truth).has_value());
  // Overlapping a little (IoU 0.2 < kMatchingIou) is not the face either.
  const cv::Rect2f near = face_box_of_landmarks({340, 120, 60, 60}, kCascadeOffsets);
  EXPECT_NEAR(box_iou(landmark_box_of_face(near), truth), 0.2f, 1e-4f);
  EXPECT_FALSE(matching_face({near}, kCascadeOffsets, truth).has_value());
}

TEST(MatchingFace, IouKnownAnswers) {
  EXPECT_FLOAT_EQ(box_iou({0, 0, 10, 10}, {5, 0, 10, 10}), 50.0f / 150.0f);
  EXPECT_FLOAT_EQ(box_iou({0, 0, 10, 10}, {20, 0, 10, 10}), 0.0f);
  EXPECT_FLOAT_EQ(box_iou({0, 0, 0, 0}, {0, 0, 0, 0}), 0.0f);
}

}  // namespace
}  // namespace shr
