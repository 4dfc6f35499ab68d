#include "shr/ui/correction_editor.h"

#include <gtest/gtest.h>

#include <fstream>

#include "shr/data/sample_io.h"
#include "shr/ui/commands.h"
#include "shr/ui/headless.h"
#include "shr/ui/review.h"
#include "shr/ui/studio.h"
#include "shr/ui/window.h"
#include "ui_test_support.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace shr {
namespace {

class CorrectionEditing : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto model = test::default_model();
    if (!model) GTEST_SKIP() << "the default model (npm package) is not available here";
    SynthConfig c;
    c.occlusion_levels = {0.16f};
    dir_ = test::scratch_dir();
    entry_ = write_sample(dir_.string(), synthesize(*model, "default", c, 41, 0));
    source_.emplace(dir_.string());
    scene_ = source_->load(0);
    serve();  // as the viewer serves every frame: the editor is of this entry now
  }
  // Serves one frame, reloading the scene as the viewer does when asked.
  ui::Corrected serve() {
    const ui::Corrected c = editor_.serve(scene_, view_);
    if (view_.requests.reload) scene_ = source_->load(0), view_.requests.reload = false;
    return c;
  }
  std::filesystem::path dir_;
  std::string entry_;
  std::optional<ui::DatasetSource> source_;
  ui::Scene scene_;
  ui::CorrectionEditor editor_;
  ui::ViewState view_;
};

// Dragging FP-net's worst FP onto its detection: shown while dragged, saved on release, and
// the sample registered again says FP-net's error there is none.
TEST_F(CorrectionEditing, ADragIsPreviewedThenSavedAndRegisteredAgain) {
  ASSERT_TRUE(scene_.registration);
  const Evaluation& before = scene_.registration->figures;
  int worst = 0;
  before.fp_net_errors.maxCoeff(&worst);
  ASSERT_GT(before.fp_net_errors[worst], 0.01f);
  const Eigen::Vector2f detected = scene_.registration->trace.detected_fps.col(worst);
  const Eigen::Matrix2Xf true_fps = scene_.sample.truth->fps;

  editor_.press({true, worst});
  editor_.drag_to(detected);
  EXPECT_EQ(serve(), ui::Corrected::Previewed);
  EXPECT_EQ(scene_.sample.truth->fps.col(worst), detected);
  EXPECT_EQ(read_sample(entry_).truth->fps, true_fps) << "nothing written while dragging";
  EXPECT_FALSE(ui::review_row(0, scene_).corrected);

  editor_.release();
  EXPECT_EQ(serve(), ui::Corrected::Saved);
  EXPECT_EQ(view_.messages.error, "");
  EXPECT_TRUE(read_sample(entry_).truth->fps.col(worst).isApprox(detected));
  EXPECT_LT(scene_.registration->figures.fp_net_errors[worst], 1e-5f);
  EXPECT_TRUE(ui::review_row(0, scene_).corrected);
  EXPECT_EQ(read_sample(kept_original_path(entry_)).truth->fps, true_fps);
  ASSERT_TRUE(editor_.corrections());
  EXPECT_EQ(editor_.corrections()->applied(), 1);

  // The table's row and its CSV say so.
  const std::string csv = (dir_ / "shr-review.csv").string();
  ui::DatasetReview review(source_->worker_copy(), csv);
  review.wait();
  review.update(0, scene_);
  EXPECT_TRUE(review.rows()[0].corrected);
  std::ifstream in(csv);
  std::string header, row;
  std::getline(in, header), std::getline(in, row);
  EXPECT_EQ(header.substr(header.rfind(',')), ",corrected");
  EXPECT_EQ(row.rfind("000000,0,", 0), 0u) << row;
  EXPECT_EQ(row.substr(row.rfind(',')), ",1") << row;
}

TEST_F(CorrectionEditing, TheOccludedFlagTogglesAndUndoRedoRewriteTheFile) {
  int shown = 0;
  while (!scene_.sample.truth->fp_visibility->visible(shown)) ++shown;
  view_.requests.correction = ui::Command::ToggleOccluded;
  EXPECT_EQ(serve(), ui::Corrected::Nothing) << "nothing picked yet";
  EXPECT_NE(view_.messages.status.find("click a true landmark first"), std::string::npos);

  editor_.press({true, shown});
  editor_.release();  // a click: the pick alone
  EXPECT_EQ(serve(), ui::Corrected::Nothing);
  ui::apply(ui::Command::ToggleOccluded, view_, scene_);
  EXPECT_EQ(serve(), ui::Corrected::Saved);
  EXPECT_TRUE(is_occluded(*read_sample(entry_).truth, {true, shown}));
  EXPECT_TRUE(scene_.registration->figures.occluded[shown]) << "registered against the new truth";

  ui::apply(ui::Command::UndoCorrection, view_, scene_);
  EXPECT_EQ(serve(), ui::Corrected::Saved);
  EXPECT_FALSE(is_occluded(*read_sample(entry_).truth, {true, shown}));
  ui::apply(ui::Command::RedoCorrection, view_, scene_);
  EXPECT_EQ(serve(), ui::Corrected::Saved);
  EXPECT_TRUE(is_occluded(*read_sample(entry_).truth, {true, shown}));
  ui::apply(ui::Command::RedoCorrection, view_, scene_);
  EXPECT_EQ(serve(), ui::Corrected::Nothing);
  EXPECT_EQ(view_.messages.status, "no correction to redo");
}

TEST_F(CorrectionEditing, AFileThatCannotBeWrittenDropsTheEditAndSaysSo) {
  const std::string original = read_sample(entry_).id;
  std::filesystem::remove(entry_);
  std::filesystem::create_directory(entry_);  // the entry's path is now a folder
  editor_.press({true, 2});
  editor_.drag_to({30, 30});
  serve();
  editor_.release();
  editor_.serve(scene_, view_);
  EXPECT_NE(view_.messages.error.find(entry_), std::string::npos) << view_.messages.error;
  EXPECT_NE(view_.messages.error.find("the edit is dropped"), std::string::npos);
  EXPECT_EQ(editor_.corrections()->applied(), 0);
  EXPECT_TRUE(std::filesystem::is_directory(entry_));
}

// The annotators' flow as the window runs it: frames of the real Studio, whose requests (the
// editor's press, drag and release, undo, the next sample) are served at the next frame, with
// the residual arrows of the hypothesis on. A correction used to end the viewer here
// (std::length_error in the renderer's residuals once the corrected sample reloaded).
TEST_F(CorrectionEditing, TheViewerServesACorrectionAndGoesOn) {
  ui::ViewState view;
  view.layers.residuals = true;
  std::optional<ui::HeadlessStudio> viewer;
  try {
    viewer.emplace(*source_, view, 640, 480);
  } catch (const std::exception& e) {
    GTEST_SKIP() << "no headless OpenGL here: " << e.what();
  }
  ui::Studio& studio = viewer->studio();
  const auto frame = [&] { ASSERT_NO_THROW(viewer->frame()); };
  frame();
  ASSERT_NE(studio.hypothesis(), nullptr);
  const Eigen::Vector2f moved_to = studio.scene().sample.truth->fps.col(4) + Eigen::Vector2f(3, -2);

  studio.corrections().press({true, 4});
  studio.corrections().drag_to(moved_to);
  frame();
  studio.corrections().release();
  frame();  // saved, and the corrected sample registered again
  frame();  // and drawn
  EXPECT_EQ(studio.view().messages.error, "");
  EXPECT_TRUE(read_sample(entry_).truth->fps.col(4).isApprox(moved_to));
  EXPECT_TRUE(studio.scene().sample.truth->fps.col(4).isApprox(moved_to));
  ASSERT_NE(studio.hypothesis(), nullptr);

  ui::apply(ui::Command::UndoCorrection, studio.view(), studio.scene());
  frame();
  frame();
  EXPECT_EQ(studio.view().messages.error, "");
  EXPECT_FALSE(read_sample(entry_).truth->fps.col(4).isApprox(moved_to));
  ui::apply(ui::Command::NextMove, studio.view(), studio.scene());
  frame();
  EXPECT_NE(studio.hypothesis(), nullptr);
}

TEST(Corrections, GeneratedSamplesSayWhyTheyCannotBeCorrected) {
  const auto source = test::default_sample_source();
  if (!source) GTEST_SKIP() << "the default model (npm package) is not available here";
  const ui::Scene generated = source->load(0);
  EXPECT_EQ(ui::why_not_correctable(generated),
            "the sample is generated, not read from a file (shr synth writes it)");
  EXPECT_EQ(ui::why_not_correctable(ui::Scene{}), "the sample has no ground truth");
}

TEST(Corrections, CtrlZUndoesAndCtrlYOrCtrlShiftZRedo) {
  EXPECT_EQ(ui::command_for_ctrl_key(GLFW_KEY_Z, false), ui::Command::UndoCorrection);
  EXPECT_EQ(ui::command_for_ctrl_key(GLFW_KEY_Z, true), ui::Command::RedoCorrection);
  EXPECT_EQ(ui::command_for_ctrl_key(GLFW_KEY_Y, false), ui::Command::RedoCorrection);
  EXPECT_EQ(ui::command_for_ctrl_key(GLFW_KEY_Q, false), std::nullopt);
  EXPECT_EQ(ui::command_for_key(GLFW_KEY_U, false), ui::Command::ToggleOccluded);
}

}  // namespace
}  // namespace shr
