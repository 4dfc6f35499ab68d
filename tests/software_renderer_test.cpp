#include "shr/model/software_renderer.h"

#include <gtest/gtest.h>

#include <limits>

namespace shr {
namespace {

// Two squares facing the camera: a near one (z = 10) over the left half of a far one (z = 0).
struct TwoSquares {
  Eigen::Matrix3Xf vertices{3, 8};
  Eigen::Matrix3Xi triangles{3, 4};
  TwoSquares() {
    vertices << -40, 40, 40, -40, -40, 0, 0, -40,  // far: x in [-40, 40], near: [-40, 0]
        -30, -30, 30, 30, -20, -20, 20, 20,        //
        0, 0, 0, 0, 10, 10, 10, 10;
    triangles << 0, 0, 4, 4, 1, 2, 5, 6, 2, 3, 6, 7;
  }
};

// The squares seen frontally at scale 1, centred in a 100 x 80 image.
RenderedFace render_squares(const RenderOptions& options,
                            const std::optional<Eigen::Matrix3Xf>& color = std::nullopt) {
  const TwoSquares s;
  RenderOptions o = options;
  o.size = {100, 80};
  const auto pose = WeakPerspective::from_angles(1.0f, 0, 0, 0, {50.0f, 40.0f});
  return render_face(s.vertices, s.triangles, color, pose, o);
}

TEST(SoftwareRenderer, FillsTheProjectedTrianglesOnly) {
  const RenderOptions o;
  const RenderedFace r = render_squares(o);
  // The far square spans x 10..90, y 10..70; outside it the depth stays empty.
  EXPECT_EQ(r.depth.at<float>(0, 0), -std::numeric_limits<float>::infinity());
  EXPECT_EQ(r.image.at<cv::Vec3b>(0, 0), o.background_top);
  EXPECT_EQ(r.image.at<cv::Vec3b>(79, 0), o.background_bottom);
  EXPECT_FLOAT_EQ(r.depth.at<float>(40, 80), 0.0f);   // far square only
  EXPECT_FLOAT_EQ(r.depth.at<float>(40, 30), 10.0f);  // the near square wins the z-test
  // Facing the light's direction partly: shaded, brighter than the ambient term alone.
  const cv::Vec3b lit = r.image.at<cv::Vec3b>(40, 80);
  EXPECT_GT(lit[0], 255 * o.albedo.x() * o.ambient);
  EXPECT_GT(lit[0], lit[2]);  // skin albedo: more red than blue
}

TEST(SoftwareRenderer, VisibilityFollowsTheDepthBuffer) {
  const RenderedFace r = render_squares({});
  // A point on the far square behind the near one is hidden; beside it, it is seen.
  EXPECT_FALSE(r.visible({30, 40}, 0.0f, 1.0f));
  EXPECT_TRUE(r.visible({80, 40}, 0.0f, 1.0f));
  EXPECT_TRUE(r.visible({30, 40}, 10.0f, 1.0f));
  EXPECT_FALSE(r.visible({-3, 40}, 100.0f, 1.0f));  // outside the image
}

TEST(SoftwareRenderer, UsesPerVertexColour) {
  RenderOptions o;
  o.ambient = 1.0f;  // no lighting: the colour itself
  Eigen::Matrix3Xf color = Eigen::Matrix3Xf::Zero(3, 8);
  color.row(2).setOnes();  // blue
  const RenderedFace r = render_squares(o, color);
  EXPECT_EQ(r.image.at<cv::Vec3b>(40, 80), cv::Vec3b(0, 0, 255));
}

}  // namespace
}  // namespace shr
