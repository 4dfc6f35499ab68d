#include "shr/projected_model.h"

#include <gtest/gtest.h>

#include "shr/rendered_sample.h"
#include "test_support.h"

namespace shr {
namespace {

template <size_t N>
int count(const std::array<bool, N>& flags) {
  return static_cast<int>(std::count(flags.begin(), flags.end(), true));
}

TEST(ProjectedModel, FrontalFaceHidesNoFp) {
  const auto model = test::default_model();
  SHR_SKIP_WITHOUT(model, "the default model (npm package)");
  SamplePose pose;
  pose.yaw = pose.pitch = pose.roll = 0.0f;
  const RenderedSample s = render_sample(*model, pose);
  const ProjectedModel p = project_model(*model, s.vertices, s.pose, &s.render);
  EXPECT_EQ(count(p.fp_self_occluded), 0);
  // FPs land where the pose puts them: the chin below the nose tip, eyes left to right.
  EXPECT_GT(p.fps(1, kChinFp), p.fps(1, kNoseTipFp));
  EXPECT_LT(p.fps(0, 6), p.fps(0, 11));
}

TEST(ProjectedModel, TurnedFaceHidesTheFarEyeCorner) {
  const auto model = test::default_model();
  SHR_SKIP_WITHOUT(model, "the default model (npm package)");
  SamplePose pose;
  pose.yaw = 70.0f;  // turns to the subject's left: the left eye's outer corner goes behind
  pose.pitch = pose.roll = 0.0f;
  const RenderedSample s = render_sample(*model, pose);
  const ProjectedModel p = project_model(*model, s.vertices, s.pose, &s.render);
  EXPECT_TRUE(p.fp_self_occluded[11]) << "l_eye_outer";
  EXPECT_FALSE(p.fp_self_occluded[6]) << "r_eye_outer";
  EXPECT_FALSE(p.fp_self_occluded[kNoseTipFp]);
}

TEST(ProjectedModel, WithoutADepthBufferNothingIsHidden) {
  const auto model = test::default_model();
  SHR_SKIP_WITHOUT(model, "the default model (npm package)");
  const RenderedSample s = render_sample(*model, SamplePose{});
  const ProjectedModel p = project_model(*model, s.vertices, s.pose);
  EXPECT_EQ(count(p.fp_self_occluded) + count(p.nfp_self_occluded), 0);
  EXPECT_EQ(p.vertices.cols(), model->vertex_count());
}

TEST(RenderedSample, FramesTheFaceAsAsked) {
  const auto model = test::default_model();
  SHR_SKIP_WITHOUT(model, "the default model (npm package)");
  SamplePose pose;
  pose.size = {400, 300};
  pose.face_fraction = 0.5f;
  const RenderedSample s = render_sample(*model, pose);
  Eigen::Matrix3Xf ibug(3, 68);
  for (int i = 0; i < 68; ++i) ibug.col(i) = s.vertices.col(model->landmarks.ibug68[i]);
  const Eigen::Matrix2Xf x = s.pose.project(ibug);
  const float height = x.row(1).maxCoeff() - x.row(1).minCoeff();
  EXPECT_NEAR(height, 150.0f, 0.01f);
  EXPECT_NEAR(0.5f * (x.row(0).maxCoeff() + x.row(0).minCoeff()), 199.5f, 0.01f);
  EXPECT_EQ(s.render.image.size(), cv::Size(400, 300));
}

TEST(RenderedSample, RejectsBadPoses) {
  const auto model = test::default_model();
  SHR_SKIP_WITHOUT(model, "the default model (npm package)");
  SamplePose pose;
  pose.size = {0, 100};
  EXPECT_THROW(render_sample(*model, pose), std::invalid_argument);
  pose = SamplePose{};
  pose.yaw = std::nanf("");
  EXPECT_THROW(render_sample(*model, pose), std::invalid_argument);
}

}  // namespace
}  // namespace shr
