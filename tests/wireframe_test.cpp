// The wireframe's hidden-line removal: edges of the triangles that face the camera, known
// answers on an open box.
#include "shr/ui/wireframe.h"

#include <gtest/gtest.h>

#include "shr/model/weak_perspective.h"

namespace shr {
namespace {

// A unit cube without its back face (z = -1): front z = +1, four sides, triangles wound
// counter-clockwise seen from outside.
struct OpenBox {
  Eigen::Matrix3Xf vertices;
  Eigen::Matrix3Xi triangles;
  OpenBox() {
    vertices.resize(3, 8);
    for (int i = 0; i < 8; ++i)
      vertices.col(i) = Eigen::Vector3f(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    // Each quad a, b, c, d counter-clockwise from outside, as two triangles.
    const int quads[5][4] = {{4, 5, 7, 6}, {1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3}, {0, 1, 5, 4}};
    triangles.resize(3, 10);
    for (int q = 0; q < 5; ++q) {
      triangles.col(2 * q) << quads[q][0], quads[q][1], quads[q][2];
      triangles.col(2 * q + 1) << quads[q][0], quads[q][2], quads[q][3];
    }
  }
};

int visible_edge_count(const OpenBox& box, const Eigen::Matrix3Xi& triangles, float yaw) {
  const ui::Wireframe w(triangles, ui::front_winding(box.vertices, triangles));
  const WeakPerspective pose = WeakPerspective::from_angles(50, yaw, 0, 0, {100, 100});
  return static_cast<int>(w.visible_edges(pose.project(box.vertices)).size() / 2);
}

TEST(Wireframe, KeepsTheEdgesOfTrianglesFacingTheCamera) {
  const OpenBox box;
  EXPECT_EQ(ui::Wireframe(box.triangles, 1.0f).edge_count(), 12 + 5) << "cube edges + diagonals";
  EXPECT_EQ(ui::front_winding(box.vertices, box.triangles), 1.0f);
  // Frontal: the front face only (its 4 sides and diagonal); the sides are edge-on.
  EXPECT_EQ(visible_edge_count(box, box.triangles, 0), 5);
  // Turned: the front face and one side, sharing an edge.
  EXPECT_EQ(visible_edge_count(box, box.triangles, 30), 9);
  EXPECT_EQ(visible_edge_count(box, box.triangles, -30), 9);
  // Turned past 90 degrees: the front face is hidden, one side faces the camera.
  EXPECT_EQ(visible_edge_count(box, box.triangles, 120), 5);
}

TEST(Wireframe, AMeshWoundTheOtherWayShowsTheSameEdges) {
  const OpenBox box;
  Eigen::Matrix3Xi flipped = box.triangles;
  flipped.row(1).swap(flipped.row(2));
  EXPECT_EQ(ui::front_winding(box.vertices, flipped), -1.0f);
  EXPECT_EQ(visible_edge_count(box, flipped, 0), 5);
  EXPECT_EQ(visible_edge_count(box, flipped, 30), 9);
}

}  // namespace
}  // namespace shr
