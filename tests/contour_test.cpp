#include "shr/model/contour.h"

#include <gtest/gtest.h>

#include <cmath>

#include "shr/model/face_model_io.h"
#include "test_support.h"

namespace shr {
namespace {

constexpr float kDeg = static_cast<float>(M_PI) / 180.0f;

// A head-like cylinder of radius 80 mm about the y axis; vertex k sits at azimuth
// phi = -180 + k degrees (phi = 0 faces the camera, phi < 0 is the subject's right). Every
// NFP uses vertex 180 (phi = 0) but contour_03 (right) and contour_15 (left), whose candidate
// lines are the whole back-to-front half circle on their side.
FaceModel cylinder_model() {
  FaceModel m;
  m.mean.resize(3, 361);
  for (int k = 0; k <= 360; ++k) {
    const float phi = (-180.0f + k) * kDeg;
    m.mean.col(k) << 80.0f * std::sin(phi), 0.0f, 80.0f * std::cos(phi);
  }
  for (auto& nfp : m.landmarks.nfp) nfp = {180};
  for (int k = 0; k <= 180; ++k) m.landmarks.nfp[2].push_back(k);     // phi in [-180, 0]
  for (int k = 180; k <= 360; ++k) m.landmarks.nfp[14].push_back(k);  // phi in [0, 180]
  return m;
}

float azimuth(int vertex) { return -180.0f + vertex; }

TEST(Contour, MarchesToTheSilhouetteOfACylinder) {
  const FaceModel m = cylinder_model();
  // Under yaw theta a point at azimuth phi has x' = r sin(phi + theta): the silhouette on the
  // subject's right is at phi = -90 - theta, on the left at phi = 90 - theta.
  for (float yaw : {-60.0f, -30.0f, 0.0f, 20.0f, 45.0f, 80.0f}) {
    const auto pose = WeakPerspective::from_angles(1.0f, yaw, 0, 0, {0, 0});
    const auto chosen = march_contour(m, m.mean, pose);
    EXPECT_NEAR(azimuth(chosen[2]), -90.0f - yaw, 1.0f) << "yaw " << yaw;
    EXPECT_NEAR(azimuth(chosen[14]), 90.0f - yaw, 1.0f) << "yaw " << yaw;
    EXPECT_EQ(chosen[0], 180);  // single-vertex NFPs keep their vertex
  }
}

TEST(Contour, RollDoesNotChangeTheChoice) {
  const FaceModel m = cylinder_model();
  const auto upright = march_contour(m, m.mean, WeakPerspective::from_angles(1, 35, 10, 0, {}));
  for (float roll : {-30.0f, 15.0f, 30.0f}) {
    const auto rolled = march_contour(m, m.mean, WeakPerspective::from_angles(1, 35, 10, roll, {}));
    EXPECT_EQ(rolled, upright) << "roll " << roll;
  }
}

TEST(Contour, IctFarSideMovesOntoTheCheekAndNearSideStaysOnTheJaw) {
  const auto path = test::ict_model_path();
  SHR_SKIP_WITHOUT(path, "../shared/models/ict-facekit");
  const FaceModel model = load_face_model(path->string());
  const auto at = [&](float yaw) {
    return march_contour(model, model.mean, WeakPerspective::from_angles(1, yaw, 0, 0, {}));
  };
  const auto frontal = at(0), left = at(40), right = at(-40);
  // yaw > 0 turns the subject's left cheek (contour_15) away: its silhouette runs over the
  // cheek, further forward and further in. yaw < 0 does the same to contour_03.
  EXPECT_GT(model.mean(2, left[14]), model.mean(2, frontal[14]) + 5.0f);
  EXPECT_LT(std::abs(model.mean(0, left[14])), std::abs(model.mean(0, frontal[14])));
  EXPECT_GT(model.mean(2, right[2]), model.mean(2, frontal[2]) + 5.0f);
  // The side turned towards the camera keeps its silhouette on the jaw line, never forward.
  EXPECT_LE(model.mean(2, left[2]), model.mean(2, frontal[2]) + 1e-3f);
  EXPECT_LE(model.mean(2, right[14]), model.mean(2, frontal[14]) + 1e-3f);
}

TEST(Contour, DefaultModelFarSideMovesOntoTheCheek) {
  const auto model = test::default_model();
  SHR_SKIP_WITHOUT(model, "the default model");
  const auto frontal =
      march_contour(*model, model->mean, WeakPerspective::from_angles(1, 0, 0, 0, {}));
  const auto turned =
      march_contour(*model, model->mean, WeakPerspective::from_angles(1, 40, 0, 0, {}));
  EXPECT_LT(std::abs(model->mean(0, turned[14])), std::abs(model->mean(0, frontal[14])));
}

}  // namespace
}  // namespace shr
