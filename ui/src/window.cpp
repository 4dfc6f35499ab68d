#include "shr/ui/window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <Eigen/LU>
#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "shr/ui/commands.h"
#include "shr/ui/gl.h"
#include "shr/ui/imgui_setup.h"
#include "shr/ui/layers.h"
#include "shr/ui/studio.h"

namespace shr::ui {

namespace {

std::string glfw_error;

void on_glfw_error(int, const char* description) { glfw_error = description; }

// GLFW's library state and one window, released in order.
class GlfwWindow {
 public:
  GlfwWindow(int width, int height) {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) {
      throw std::runtime_error("cannot open a window (" + glfw_error +
                               "); with no display, use --render-to FILE.png");
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, "SHR Studio", nullptr, nullptr);
    if (!window_) {
      glfwTerminate();
      throw std::runtime_error("cannot create an OpenGL 3.3 core window (" + glfw_error + ")");
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
  }
  ~GlfwWindow() {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;
  GLFWwindow* get() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

// What the key callback reaches through the window's user pointer.
struct WindowState {
  Studio* studio;
  SaveSession save;
};

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
  if ((action != GLFW_PRESS && action != GLFW_REPEAT) || ImGui::GetIO().WantCaptureKeyboard) return;
  if (key == GLFW_KEY_ESCAPE) {
    glfwSetWindowShouldClose(window, GLFW_TRUE);
    return;
  }
  auto& state = *static_cast<WindowState*>(glfwGetWindowUserPointer(window));
  Studio& studio = *state.studio;
  if (key == GLFW_KEY_S && (mods & GLFW_MOD_CONTROL)) {
    if (!state.save) return;
    try {
      studio.view().messages.status = state.save(studio.view());
    } catch (const std::exception& e) {
      studio.view().messages.error = e.what();
    }
    return;
  }
  const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
  const auto command =
      mods & GLFW_MOD_CONTROL ? command_for_ctrl_key(key, shift) : command_for_key(key, shift);
  if (command) apply(*command, studio.view(), studio.scene());
}

// The mouse over the image: the wheel zooms about the cursor; a left drag with Shift draws the
// face's landmark box (the sample is detected and registered again around it), one that
// starts on an SP moves it (a what-if, refitted by core each frame), one that starts on a
// shown true landmark corrects it (correction_editor.h), any other pans; hovering a landmark
// of the hypothesis shows its samples, and a click on it pins them in the panel; a click (no
// drag) in the box of another face the detector found registers that face.
class MouseHandler {
 public:
  void handle(Studio& studio, const cv::Size& image, int fb_w, int fb_h, float fb_scale) {
    ViewState& view = studio.view();
    const ImGuiIO& io = ImGui::GetIO();
    view.nav.hover.reset();
    CorrectionEditor& corrections = studio.corrections();
    if (io.WantCaptureMouse) {
      dragged_sp_ = -1;
      corrections.release();  // a drag that left the image ends where it was
      return;
    }
    const Eigen::Vector2f cursor(io.MousePos.x * fb_scale, io.MousePos.y * fb_scale);
    const Eigen::Matrix3f to_fb = image_to_framebuffer(image, view, fb_w, fb_h);
    const Eigen::Vector2f under =
        to_fb.topLeftCorner<2, 2>().inverse() * (cursor - to_fb.topRightCorner<2, 1>());
    if (io.MouseWheel != 0.0f) {
      Camera& camera = view.camera;
      camera.zoom = std::clamp(camera.zoom * std::pow(1.15f, io.MouseWheel), 0.1f, 40.0f);
      const Eigen::Matrix3f after = image_to_framebuffer(image, view, fb_w, fb_h);
      camera.pan += cursor - (after.topLeftCorner<2, 2>() * under + after.topRightCorner<2, 1>());
    }
    const HypothesisOverlay* h = studio.hypothesis();
    const Registration* r = studio.scene().registration ? &*studio.scene().registration : nullptr;
    // A marker's radius, in image pixels.
    const float radius = 0.5f * view.layers.marker_size * 1.4f / to_fb(0, 0);
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      box_from_.reset();
      if (io.KeyShift) box_from_ = under;
      dragged_sp_ = h && r && view.nav.move >= kMoveInitial && !box_from_ ? nearest_sp(*h, under, radius) : -1;
      if (h) pressed_on_ = nearest_landmark(*h, under, radius);
      if (dragged_sp_ < 0 && !box_from_) press_on_truth(studio, under, radius);
      clicked_ = dragged_sp_ < 0 && !box_from_ && !pressed_on_ && !corrections.dragging();
    }
    if (box_from_) {
      const cv::Rect2f box(cv::Point2f(box_from_->x(), box_from_->y()), cv::Point2f(under.x(), under.y()));
      view.nav.drawing_box = box;
      if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
        if (box.width >= 4 && box.height >= 4) view.requests.face_box = box;
        box_from_.reset();
        view.nav.drawing_box.reset();
      }
      return;
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
      if (dragged_sp_ >= 0) {
        if (!view.nav.what_if) view.nav.what_if = what_if_from(*r, view.nav.move);
        view.nav.what_if->sps.col(dragged_sp_) = under;
      } else if (corrections.dragging()) {
        corrections.drag_to(under);
      } else {
        view.camera.pan += Eigen::Vector2f(io.MouseDelta.x, io.MouseDelta.y) * fb_scale;
      }
      pressed_on_.reset();
      clicked_ = false;
    }
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
      if (pressed_on_) view.nav.inspect = pressed_on_;
      const bool moved = io.MouseDragMaxDistanceSqr[0] >= io.MouseDragThreshold * io.MouseDragThreshold;
      if (clicked_ && !moved && view.layers.face_box)
        if (const auto other = other_detected_face_at(studio.scene().sample, cv::Point2f(under.x(), under.y())))
          view.requests.face_box = *other;
      clicked_ = false;
      dragged_sp_ = -1;
      pressed_on_.reset();
      corrections.release();
    }
    if (h && h->valid && dragged_sp_ < 0) view.nav.hover = nearest_landmark(*h, under, radius);
  }

 private:
  static void press_on_truth(Studio& studio, const Eigen::Vector2f& under, float radius) {
    const Scene& scene = studio.scene();
    if (!studio.view().layers.landmarks || !why_not_correctable(scene).empty()) return;
    const GroundTruth& truth = *scene.sample.truth;
    if (const auto l = nearest_landmark(truth.fps, truth.nfps, under, radius))
      studio.corrections().press(*l);
  }
  int dragged_sp_ = -1;
  bool clicked_ = false;  // a press that has not dragged
  std::optional<Eigen::Vector2f> box_from_;
  std::optional<LandmarkRef> pressed_on_;
};

}  // namespace

std::optional<Command> command_for_key(int key, bool shift) {
  // A layer's row with Shift takes its key with Shift; one without takes its key otherwise.
  const LayerRow* plain = nullptr;
  for (const LayerRow& row : layer_table()) {
    if (row.key != key) continue;
    if (row.shift == shift) return row.toggle;
    if (!row.shift) plain = &row;
  }
  if (plain) return plain->toggle;
  switch (key) {
    case GLFW_KEY_RIGHT:
      return shift ? Command::NextRun : Command::NextMove;
    case GLFW_KEY_LEFT:
      return shift ? Command::PreviousRun : Command::PreviousMove;
    case GLFW_KEY_UP:
      return Command::NextIteration;
    case GLFW_KEY_DOWN:
      return Command::PreviousIteration;
    case GLFW_KEY_HOME:
      return Command::InitialHypothesis;
    case GLFW_KEY_END:
    case GLFW_KEY_B:
      return Command::BestHypothesis;
    case GLFW_KEY_A:
      return Command::FpAllHypothesis;
    case GLFW_KEY_V:
      return Command::FpVisHypothesis;
    case GLFW_KEY_PAGE_DOWN:
    case GLFW_KEY_RIGHT_BRACKET:
      return Command::NextSample;
    case GLFW_KEY_PAGE_UP:
    case GLFW_KEY_LEFT_BRACKET:
      return Command::PreviousSample;
    case GLFW_KEY_BACKSPACE:
      return Command::ClearWhatIf;
    case GLFW_KEY_F2:
      return Command::ToggleReview;
    case GLFW_KEY_N:
      return shift ? Command::PreviousFailure : Command::NextFailure;
    case GLFW_KEY_F:
      return Command::ToggleFlag;
    case GLFW_KEY_U:
      return Command::ToggleOccluded;
    case GLFW_KEY_H:
      return Command::NextMapLayer;
    case GLFW_KEY_P:
      return Command::NextPolicy;
    case GLFW_KEY_SPACE:
      return Command::TogglePlay;
    case GLFW_KEY_SLASH:  // ?, beside the help's F1
      return shift ? std::optional<Command>(Command::ToggleHelp) : std::nullopt;
    case GLFW_KEY_R:
      return Command::ResetView;
    default:
      return std::nullopt;
  }
}

std::optional<Command> command_for_ctrl_key(int key, bool shift) {
  if (key == GLFW_KEY_Z) return shift ? Command::RedoCorrection : Command::UndoCorrection;
  if (key == GLFW_KEY_Y) return Command::RedoCorrection;
  return std::nullopt;
}

void run_window(SampleSource& source, const ViewState& initial, int width, int height,
                const SaveSession& save) {
  GlfwWindow window(width, height);
  ImGuiSession imgui;
  {
    Studio studio(source, initial);
    WindowState state{&studio, save};
    glfwSetWindowUserPointer(window.get(), &state);
    glfwSetKeyCallback(window.get(), on_key);  // before ImGui, which chains to it
    ImGui_ImplGlfw_InitForOpenGL(window.get(), true);
    const cv::Size no_image(1, 1);
    MouseHandler mouse;
    double last = glfwGetTime();
    while (!glfwWindowShouldClose(window.get())) {
      glfwPollEvents();
      const double now = glfwGetTime();
      advance_playback(studio.view(), studio.scene(), now - last);
      last = now;
      int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
      glfwGetFramebufferSize(window.get(), &fb_w, &fb_h);
      glfwGetWindowSize(window.get(), &win_w, &win_h);
      if (fb_w == 0 || fb_h == 0) {  // minimised
        glfwWaitEvents();
        continue;
      }
      ImGui_ImplGlfw_NewFrame();
      const cv::Mat& image = studio.scene().sample.image;
      mouse.handle(studio, image.empty() ? no_image : image.size(), fb_w, fb_h,
                   static_cast<float>(fb_w) / std::max(win_w, 1));
      studio.frame(fb_w, fb_h);
      glfwSwapBuffers(window.get());
    }
    ImGui_ImplGlfw_Shutdown();
  }
}

}  // namespace shr::ui
