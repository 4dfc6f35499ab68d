// The viewer's mesh layers drawn headlessly: the hypothesis's registered mesh (wireframe, and
// its surface shaded by OpenGL) on every sample with maps, with or without a true pose and for
// the model the user named; the true mesh as a layer of its own; the face box.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "shr/data/sample_io.h"
#include "shr/model/software_renderer.h"
#include "shr/ui/headless.h"
#include "shr/ui/overlay_renderer.h"
#include "shr/ui/sample_source.h"
#include "ui_test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 640, kHeight = 480;

Eigen::Vector2i to_framebuffer(const Eigen::Vector2f& p, const cv::Size& image, const ui::ViewState& v) {
  const Eigen::Vector3f q = ui::image_to_framebuffer(image, v, kWidth, kHeight) * p.homogeneous();
  return {static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y()))};
}

class MeshLayers : public test::DefaultScene {
 protected:
  void SetUp() override {
    DefaultScene::SetUp();
    if (!IsSkipped()) ASSERT_TRUE(scene_.mesh);
  }
  cv::Mat render(ui::SampleSource& source, const ui::ViewState& v) {
    const ui::HeadlessFrame f = ui::render_headless(source, v, kWidth, kHeight);
    EXPECT_EQ(f.error, "");
    return f.image;
  }
  cv::Mat render(const ui::ViewState& v) { return render(*source_, v); }
  // The built-in sample saved as a dataset entry, its true pose dropped as a photo has none.
  fs::path photo_like_dataset() {
    const fs::path dir = test::scratch_dir() / "mesh_layers_photo_like";
    fs::remove_all(dir);
  fs::create_directories(dir);
    Sample s = scene_.sample;
    s.truth->pose.reset();
    write_sample(dir.string(), s);
    return dir;
  }
};

TEST_F(MeshLayers, TheRegisteredMeshIsDrawnWhereTheHypothesisPoseProjectsIt) {
  ui::ViewState v = test::bare_view();
  v.nav.move = 100;
  v.layers.mesh = true;
  const cv::Mat drawn = test::pixels_of(render(v), ui::kMeshColor);
  ASSERT_GT(cv::countNonZero(drawn), 500);
  const ui::HypothesisOverlay h = ui::hypothesis_at(*scene_.registration, 100);
  const cv::Rect2f box = bounding_box(h.projected.vertices);
  const cv::Size size = scene_.sample.image.size();
  const Eigen::Vector2i lo = to_framebuffer({box.x, box.y}, size, v);
  const Eigen::Vector2i hi = to_framebuffer({box.br().x, box.br().y}, size, v);
  const cv::Rect drawn_box = cv::boundingRect(drawn);
  EXPECT_GE(drawn_box.x, lo.x() - 2);
  EXPECT_GE(drawn_box.y, lo.y() - 2);
  EXPECT_LE(drawn_box.br().x, hi.x() + 3);
  EXPECT_LE(drawn_box.br().y, hi.y() + 3);
  EXPECT_GT(drawn_box.area(), 0.5 * (hi - lo).prod()) << "the wireframe spans the face";
  v.layers.mesh = false;
  EXPECT_EQ(cv::countNonZero(test::pixels_of(render(v), ui::kMeshColor)), 0);
}

// Shaded by OpenGL with a depth test: only the nearest surface shows, so at half opacity a
// pixel where the nose hides the far cheek (yaw 35) is the surface blended once.
TEST_F(MeshLayers, TheShadedSurfaceCoversTheFaceOnceAndNotTheBackground) {
  ui::ViewState v = test::bare_view();
  v.layers.shaded = true;
  const cv::Mat opaque = render(v);
  v.layers.shaded_opacity = 0.5f;
  const cv::Mat half = render(v);
  v.layers.shaded = false;
  const cv::Mat none = render(v);
  const ui::HypothesisOverlay h = ui::hypothesis_at(*scene_.registration, ui::kMoveInitial);
  const Eigen::Vector2i nose = to_framebuffer(h.projected.fps.col(13), scene_.sample.image.size(), v);
  const cv::Vec3b surface = opaque.at<cv::Vec3b>(nose.y(), nose.x());
  const cv::Vec3b background = none.at<cv::Vec3b>(nose.y(), nose.x());
  EXPECT_GT(cv::norm(cv::Vec3d(surface) - cv::Vec3d(background)), 60.0) << "the nose is covered";
  EXPECT_GT(surface[2], surface[0]) << "in the clay tint (blue over red)";
  const cv::Vec3b blended = half.at<cv::Vec3b>(nose.y(), nose.x());
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(blended[c], 0.5 * surface[c] + 0.5 * background[c], 3.0);
  EXPECT_EQ(opaque.at<cv::Vec3b>(2, 2), none.at<cv::Vec3b>(2, 2)) << "the corner is off the face";
}

// The surface is posed in the vertex shader and its back faces culled: at a move (after the
// initial hypothesis was drawn) it covers the pixels core's software renderer covers at that
// move's pose. The default face is an open mask seen from the front, so culling the wrong
// winding would leave it uncovered.
TEST_F(MeshLayers, TheShadedSurfaceCoversWhatCoresRendererCoversAtTheMovesPose) {
  ui::ViewState v = test::bare_view();
  v.nav.move = 100;
  v.layers.shaded = true;
  v.layers.shaded_opacity = 1.0f;
  const cv::Mat shaded = render(v);
  v.layers.shaded = false;
  const cv::Mat none = render(v);
  const ui::Registration& r = *scene_.registration;
  RenderOptions options;
  options.size = scene_.sample.image.size();
  const RenderedFace core = render_face(r.registered->vertices, r.registered->model->triangles,
                                        std::nullopt, r.trace.moves[100].pose, options);
  int both = 0, either = 0;
  for (int y = 0; y < options.size.height; ++y) {
    for (int x = 0; x < options.size.width; ++x) {
      const Eigen::Vector2i p = to_framebuffer(Eigen::Vector2f(x, y), options.size, v);
      if (p.x() < 0 || p.y() < 0 || p.x() >= kWidth || p.y() >= kHeight) continue;
      const bool by_core = std::isfinite(core.depth.at<float>(y, x));
      const bool by_gl = cv::norm(cv::Vec3d(shaded.at<cv::Vec3b>(p.y(), p.x())) -
                                  cv::Vec3d(none.at<cv::Vec3b>(p.y(), p.x()))) > 12.0;
      both += by_core && by_gl;
      either += by_core || by_gl;
    }
  }
  ASSERT_GT(either, 2000) << "the face covers a good part of the image";
  EXPECT_GT(static_cast<double>(both) / either, 0.97) << both << " of " << either;
}

TEST_F(MeshLayers, TheTrueMeshIsALayerApartFromTheHypothesis) {
  ui::ViewState v = test::bare_view();
  v.layers.true_mesh = true;
  const cv::Mat truth_only = render(v);
  EXPECT_GT(cv::countNonZero(test::pixels_of(truth_only, ui::kTrueMeshColor)), 500);
  EXPECT_EQ(cv::countNonZero(test::pixels_of(truth_only, ui::kMeshColor)), 0);
  v.layers.mesh = true;
  const cv::Mat both = render(v);
  EXPECT_GT(cv::countNonZero(test::pixels_of(both, ui::kTrueMeshColor)), 100);
  EXPECT_GT(cv::countNonZero(test::pixels_of(both, ui::kMeshColor)), 500);
}

// A photo has no true pose: the registered mesh is drawn all the same, the true one is not.
TEST_F(MeshLayers, ASampleWithoutATruePoseShowsItsRegisteredMesh) {
  ui::DatasetSource photos(photo_like_dataset().string());
  const ui::Scene scene = photos.load(0);
  ASSERT_TRUE(scene.registration) << scene.note;
  EXPECT_FALSE(scene.mesh);
  ui::ViewState v = test::bare_view();
  v.layers.mesh = v.layers.true_mesh = true;
  const cv::Mat frame = render(photos, v);
  EXPECT_GT(cv::countNonZero(test::pixels_of(frame, ui::kMeshColor)), 500);
  EXPECT_EQ(cv::countNonZero(test::pixels_of(frame, ui::kTrueMeshColor)), 0);
}

// --model registers a dataset with that model; the true mesh stays the sample's own model.
TEST_F(MeshLayers, TheNamedModelIsRegisteredAndTheTrueMeshKeepsTheSamplesModel) {
  const auto ict = test::ict_model_path();
  if (!ict) GTEST_SKIP() << "no ../shared/models here";
  const fs::path dir = test::scratch_dir() / "mesh_layers_named_model";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_sample(dir.string(), scene_.sample);
  ui::DatasetSource named(dir.string());
  RegistrationSettings settings;
  settings.model = ict->string();
  named.engine().setup = std::make_shared<const RegistrationSetup>(settings);
  const ui::Scene scene = named.load(0);
  ASSERT_TRUE(scene.registration && scene.mesh) << scene.note;
  const FaceModel& registered = *scene.registration->registered->model;
  EXPECT_EQ(registered.vertex_count(), load_face_model(ict->string()).vertex_count());
  EXPECT_EQ(scene.mesh->vertex_count, scene_.mesh->vertex_count) << "the truth's own model";
  ui::ViewState v = test::bare_view();
  v.layers.mesh = true;
  EXPECT_GT(cv::norm(render(named, v), render(v), cv::NORM_L1), 0.0) << "another mesh is drawn";
}

TEST_F(MeshLayers, TheFaceBoxIsDrawnOnTheLandmarkBox) {
  ui::ViewState v = test::bare_view();
  v.layers.face_box = true;
  const cv::Mat box = test::pixels_of(render(v), ui::kFaceBoxColor);
  ASSERT_GT(cv::countNonZero(box), 100);
  const cv::Rect2f roi = scene_.sample.roi;
  const cv::Size size = scene_.sample.image.size();
  const Eigen::Vector2i lo = to_framebuffer({roi.x, roi.y}, size, v);
  const Eigen::Vector2i hi = to_framebuffer({roi.br().x, roi.br().y}, size, v);
  const cv::Rect drawn = cv::boundingRect(box);
  EXPECT_NEAR(drawn.x, lo.x(), 2);
  EXPECT_NEAR(drawn.y, lo.y(), 2);
  EXPECT_NEAR(drawn.br().x, hi.x(), 2);
  EXPECT_NEAR(drawn.br().y, hi.y(), 2);
  EXPECT_EQ(box.at<uint8_t>((lo.y() + hi.y()) / 2, (lo.x() + hi.x()) / 2), 0) << "an outline";
}

}  // namespace
}  // namespace shr
