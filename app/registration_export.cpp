#include "registration_export.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "shr/data/ibug_pts.h"
#include "shr/evaluation/registration_result.h"
#include "shr/model/mesh_export.h"

namespace shr::app {

namespace {

namespace fs = std::filesystem;

// A probe file written and removed: the only test of "writable" that holds for every user.
void prepare_folder(const std::string& option, const std::string& dir) {
  if (dir.empty()) return;
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw std::runtime_error(option + " " + dir + ": cannot make the folder (" + error.message() + ")");
  const fs::path probe = fs::path(dir) / ".shr-write-test";
  if (!std::ofstream(probe)) throw std::runtime_error(option + " " + dir + ": cannot write into the folder");
  fs::remove(probe, error);
}

MeshFrame mesh_frame(const std::string& name) { return name == "y-up" ? MeshFrame::YUp : MeshFrame::Image; }

}  // namespace

void add_export_options(CLI::App& c, ExportOptions& o) {
  c.add_option("--export-pts", o.pts_dir,
               "Folder to write each registration's landmarks into as 300-W .pts files, in the "
               "photo's pixels: ID.fps.pts (FP-net+SHR's 19 FPs: FP-net's where judged visible, "
               "the registered model's where judged occluded) and ID.pts (the 68 iBUG points of "
               "the model's landmark table, the jaw marched to the silhouette); ID.POLICY.* with "
               "several --policy");
  c.add_option("--export-mesh", o.mesh_dir,
               "Folder to write each registration's mesh into (ID.obj, ...): the registered shape "
               "posed by the best hypothesis, in the photo's pixels with depth at the same scale "
               "(see --mesh-frame)");
  c.add_option("--mesh-format", o.mesh_format, "The mesh file format: an id of the installed assimp's exporter")
      ->check(CLI::IsMember(mesh_export_formats()))
      ->capture_default_str();
  c.add_option("--mesh-frame", o.mesh_frame,
               "image: x right, y down as the photo's pixels, z away from the camera (OpenCV's "
               "camera axes; y-up viewers show it upside down); y-up: the same turned half a turn "
               "about x (x right, y up, z towards the camera), upright in MeshLab and Blender")
      ->check(CLI::IsMember({"image", "y-up"}))
      ->capture_default_str();
}

void prepare_exports(const ExportOptions& o) {
  prepare_folder("--export-pts", o.pts_dir);
  prepare_folder("--export-mesh", o.mesh_dir);
}

std::string result_path(const std::string& dir, const std::string& id,
                        const std::vector<std::string>& policies, const std::string& policy,
                        const std::string& extension) {
  const std::string suffix = policies.size() > 1 ? "." + policy : "";
  return (fs::path(dir) / (id + suffix + "." + extension)).string();
}

std::vector<std::string> export_registration(const ExportOptions& o, const Sample& sample,
                                             const RegistrationModel& model, const Trace& trace,
                                             const std::vector<std::string>& policies,
                                             const std::string& policy) {
  std::vector<std::string> written;
  if (!o.pts_dir.empty()) {
    written.push_back(result_path(o.pts_dir, sample.id, policies, policy, "fps.pts"));
    write_pts(written.back(), fp_net_shr_landmarks(model, trace));
    written.push_back(result_path(o.pts_dir, sample.id, policies, policy, "pts"));
    write_pts(written.back(), registered_ibug68(model, trace));
  }
  if (!o.mesh_dir.empty()) {
    const RegisteredMesh mesh = registered_mesh(model, trace);
    written.push_back(result_path(o.mesh_dir, sample.id, policies, policy, mesh_export_extension(o.mesh_format)));
    export_mesh(written.back(), o.mesh_format, posed_vertices(mesh.vertices, mesh.pose, mesh_frame(o.mesh_frame)),
                model.model->triangles);
  }
  return written;
}

}  // namespace shr::app
