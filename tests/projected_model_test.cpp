#include "shr/model/projected_model.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace shr {
namespace {

template <size_t N>
int count(const std::array<bool, N>& flags) {
  return static_cast<int>(std::count(flags.begin(), flags.end(), true));
}

// The default face at a pose, 2 px per mm, centred in 640 x 480, rendered and projected.
struct Posed {
  WeakPerspective camera;
  RenderedFace render;
  ProjectedModel projected;
  Posed(const FaceModel& m, float yaw, bool with_depth = true)
      : camera(WeakPerspective::from_angles(2.0f, yaw, 0, 0, {320, 240})),
        render(render_face(m.mean, m.triangles, m.color, camera)),
        projected(project_model(m, m.mean, camera, with_depth ? &render : nullptr)) {}
};

TEST(ProjectedModel, FrontalFaceHidesNoFp) {
  const auto model = test::default_model();
  SHR_SKIP_WITHOUT(model, "the default model (npm package)");
  const Posed p(*model, 0);
  EXPECT_EQ(count(p.projected.fp_self_occluded), 0);
  // FPs land where the pose puts them: the chin below the nose tip, eyes left to right.
  EXPECT_GT(p.projected.fps(1, kChinFp), p.projected.fps(1, kNoseTipFp));
  EXPECT_LT(p.projected.fps(0, 6), p.projected.fps(0, 11));
  // and exactly at P y for the FP's 3D point.
  const Eigen::Vector2f chin = p.camera.project(model->fp_points(model->mean).col(kChinFp)).col(0);
  EXPECT_LT((p.projected.fps.col(kChinFp) - chin).norm(), 1e-4f);
}

TEST(ProjectedModel, TurnedFaceHidesTheFarEyeCorner) {
  const auto model = test::default_model();
  SHR_SKIP_WITHOUT(model, "the default model (npm package)");
  const Posed p(*model,
                70);  // turns to the subject's left: the left eye's outer corner goes behind
  EXPECT_TRUE(p.projected.fp_self_occluded[11]) << "l_eye_outer";
  EXPECT_FALSE(p.projected.fp_self_occluded[6]) << "r_eye_outer";
  EXPECT_FALSE(p.projected.fp_self_occluded[kNoseTipFp]);
}

TEST(ProjectedModel, WithoutADepthBufferNothingIsHidden) {
  const auto model = test::default_model();
  SHR_SKIP_WITHOUT(model, "the default model (npm package)");
  const Posed p(*model, 70, false);
  EXPECT_EQ(count(p.projected.fp_self_occluded) + count(p.projected.nfp_self_occluded), 0);
  EXPECT_EQ(p.projected.vertices.cols(), model->vertex_count());
}

}  // namespace
}  // namespace shr
