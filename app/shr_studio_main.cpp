// shr-studio: the SHR Studio viewer. Opens a window on a sample, or with --render-to draws
// the same view into a PNG with no display at all.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sample_options.h"
#include "shr/face_model_io.h"
#include "shr/ui/headless.h"
#include "shr/ui/window.h"

namespace {

void write_png(const std::string& path, const cv::Mat& rgb) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error(path + ": cannot write the image (check the folder and the "
                                           ".png extension)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "SHR Studio viewer: a face model rendered at a pose, its weak-perspective projection "
      "and its 19 FPs / 21 NFPs over the image.\n"
      "With no options it opens a window on the built-in default sample (MediaPipe's "
      "canonical face at yaw 35, pitch -8, roll 6).",
      "shr-studio"};
  shr::app::SampleOptions sample;
  shr::app::add_sample_options(cli, sample);
  std::string render_to;
  int width = 1280, height = 720;
  bool no_panels = false;
  cli.add_option("--render-to", render_to,
                 "Render the view to this PNG through headless EGL (no display needed) and exit");
  cli.add_option("--width", width, "Window or image width in pixels")
      ->check(CLI::Range(1, 8192))
      ->capture_default_str();
  cli.add_option("--height", height, "Window or image height in pixels")
      ->check(CLI::Range(1, 8192))
      ->capture_default_str();
  cli.add_flag("--no-panels", no_panels, "Hide the side panel (Tab toggles it in the window)");
  CLI11_PARSE(cli, argc, argv);

  try {
    const shr::FaceModel model = shr::load_face_model(sample.model, sample.landmarks);
    shr::ui::ViewState view;
    view.show_panels = !no_panels;
    const shr::ui::Scene scene = shr::ui::make_scene(model, sample.pose());
    if (!render_to.empty()) {
      write_png(render_to, shr::ui::render_headless(scene, view, width, height));
      std::printf("wrote %s (%dx%d)\n", render_to.c_str(), width, height);
      return 0;
    }
    shr::ui::run_window(
        scene, view,
        [&model](const shr::SamplePose& pose) { return shr::ui::make_scene(model, pose); },
        width, height);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shr-studio: %s\n", e.what());
    return 1;
  }
}
