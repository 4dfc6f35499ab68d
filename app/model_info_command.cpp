// shr model-info: load a face model and describe it.
#include <cstdio>

#include "commands.h"
#include "model_options.h"
#include "shr/model/face_model_io.h"
#include "shr/model/yaw_limit.h"
#include "shr/synthetic/synthetic_world.h"

namespace shr::app {

namespace {

void print_basis(const char* what, const std::optional<LinearBasis>& basis) {
  if (!basis) {
    std::printf("%-12s none\n", what);
    return;
  }
  std::printf("%-12s %d components\n", what, basis->size());
}

template <typename Layout>
void print_table(const char* title, const Layout& layout,
                 const std::vector<int>* (*ids)(const FaceModel&, int), const FaceModel& m) {
  std::printf("\n%-4s %-18s vertices\n", title, "name");
  for (int i = 0; i < static_cast<int>(layout.size()); ++i) {
    std::printf("%-4d %-18s", i, std::string(layout[i].name).c_str());
    for (int v : *ids(m, i)) std::printf(" %d", v);
    std::printf("\n");
  }
}

void model_info(const std::string& path, const std::string& landmarks, bool table) {
  const FaceModel model = load_face_model(path, landmarks);
  const Eigen::Vector3f lo = model.mean.rowwise().minCoeff(), hi = model.mean.rowwise().maxCoeff();
  std::printf("model        %s\nsource       %s\n", model.name.c_str(), model.source.c_str());
  std::printf("vertices     %d\ntriangles    %d\n", model.vertex_count(), model.triangle_count());
  std::printf("extent (mm)  %.1f x %.1f x %.1f\n", hi.x() - lo.x(), hi.y() - lo.y(),
              hi.z() - lo.z());
  print_basis("identity", model.identity);
  print_basis("expression", model.expression);
  std::printf("color        %s\n", model.color ? "per vertex" : "none");
  const float pitch = PoseDistribution{}.pitch_max;
  std::printf("yaw limit    %.0f degrees (pitched up to %.0f and turned further, it shows its "
              "inside; shr synth's default yaw range)\n", yaw_limit(model, pitch), pitch);
  if (!table) return;
  print_table(
      "FP", fp_layout(), [](const FaceModel& m, int i) { return &m.landmarks.fp[i]; }, model);
  print_table(
      "NFP", nfp_layout(), [](const FaceModel& m, int i) { return &m.landmarks.nfp[i]; }, model);
}

}  // namespace

void add_model_info_command(CLI::App& cli) {
  struct Options {
    ModelOptions model;
    bool table = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* c = cli.add_subcommand("model-info", "Load a face model and describe it");
  add_model_options(*c, o->model);
  c->add_flag("--table", o->table,
              "Also print the FP / NFP vertex table (contour NFPs: their candidate lines)");
  c->callback([o] { model_info(o->model.model, o->model.landmarks, o->table); });
}

}  // namespace shr::app
