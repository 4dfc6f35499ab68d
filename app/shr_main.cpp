// shr: the SHR Studio command line.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sample_options.h"
#include "shr/face_model_io.h"
#include "shr/projected_model.h"

namespace {

void print_basis(const char* what, const std::optional<shr::LinearBasis>& basis) {
  if (!basis) return std::printf("%-12s none\n", what), void();
  std::printf("%-12s %d components\n", what, basis->size());
}

void model_info(const shr::app::SampleOptions& o, bool table) {
  const shr::FaceModel model = shr::load_face_model(o.model, o.landmarks);
  const Eigen::Vector3f lo = model.mean.rowwise().minCoeff(), hi = model.mean.rowwise().maxCoeff();
  std::printf("model        %s\nsource       %s\n", model.name.c_str(), model.source.c_str());
  std::printf("vertices     %d\ntriangles    %d\n", model.vertex_count(), model.triangle_count());
  std::printf("extent (mm)  %.1f x %.1f x %.1f\n", hi.x() - lo.x(), hi.y() - lo.y(),
              hi.z() - lo.z());
  print_basis("identity", model.identity);
  print_basis("expression", model.expression);
  std::printf("color        %s\n", model.color ? "per vertex" : "none");
  if (!table) return;
  std::printf("\n%-4s %-18s vertices\n", "FP", "name");
  for (int i = 0; i < shr::kNumFPs; ++i) {
    std::printf("%-4d %-18s", i, std::string(shr::fp_layout()[i].name).c_str());
    for (int v : model.landmarks.fp[i]) std::printf(" %d", v);
    std::printf("\n");
  }
  std::printf("\n%-4s %-18s vertex (or contour candidate line)\n", "NFP", "name");
  for (int i = 0; i < shr::kNumNFPs; ++i) {
    std::printf("%-4d %-18s", i, std::string(shr::nfp_layout()[i].name).c_str());
    for (int v : model.landmarks.nfp[i]) std::printf(" %d", v);
    std::printf("\n");
  }
}

void render_sample(const shr::app::SampleOptions& o, const std::string& out) {
  const shr::FaceModel model = shr::load_face_model(o.model, o.landmarks);
  const shr::RenderedSample sample = shr::render_sample(model, o.pose());
  const shr::ProjectedModel projected =
      shr::project_model(model, sample.vertices, sample.pose, &sample.render);
  cv::Mat bgr;
  cv::cvtColor(sample.render.image, bgr, cv::COLOR_RGB2BGR);
  if (!cv::imwrite(out, bgr)) throw std::runtime_error(out + ": cannot write the image");
  std::printf("wrote %s (%dx%d)\n# FP x y self_occluded\n", out.c_str(), bgr.cols, bgr.rows);
  for (int i = 0; i < shr::kNumFPs; ++i) {
    std::printf("%-18s %8.2f %8.2f %d\n", std::string(shr::fp_layout()[i].name).c_str(),
                projected.fps(0, i), projected.fps(1, i), projected.fp_self_occluded[i] ? 1 : 0);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"SHR Studio command line: face models and rendered samples.", "shr"};
  cli.require_subcommand(1);

  shr::app::SampleOptions info_options;
  bool table = false;
  CLI::App* info = cli.add_subcommand("model-info", "Load a face model and describe it");
  info->add_option("--model", info_options.model, "Face model (as shr-studio --model)")
      ->capture_default_str();
  info->add_option("--landmarks", info_options.landmarks, "Landmark sidecar JSON");
  info->add_flag("--table", table, "Also print the FP / NFP vertex table");

  shr::app::SampleOptions render_options;
  std::string out;
  CLI::App* render = cli.add_subcommand(
      "render-sample",
      "Render a model at a pose on the CPU (no GL) to an image and print its projected FPs");
  shr::app::add_sample_options(*render, render_options);
  render->add_option("--out", out, "Output image (PNG or JPEG)")->required();

  CLI11_PARSE(cli, argc, argv);
  try {
    if (*info) model_info(info_options, table);
    if (*render) render_sample(render_options, out);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shr: %s\n", e.what());
    return 1;
  }
}
