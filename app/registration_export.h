// `shr register`'s exports: a registration's results written as files others open: the
// landmarks as 300-W .pts files (--export-pts) and the registered mesh through assimp
// (--export-mesh, --mesh-format, --mesh-frame). One call per sample and policy.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "shr/data/sample.h"
#include "shr/registration/hypothesis.h"
#include "shr/registration/trace.h"

namespace shr::app {

struct ExportOptions {
  std::string pts_dir, mesh_dir;  // empty: not asked for
  std::string mesh_format = "obj";
  std::string mesh_frame = "image";
};

void add_export_options(CLI::App& c, ExportOptions& o);

// Makes the folders asked for; throws std::runtime_error naming the option and the folder
// when one cannot be made or written into (before any registration runs).
void prepare_exports(const ExportOptions& o);

// DIR/ID.EXTENSION, or DIR/ID.POLICY.EXTENSION when several policies run (as traces are named).
std::string result_path(const std::string& dir, const std::string& id,
                        const std::vector<std::string>& policies, const std::string& policy,
                        const std::string& extension);

// Writes what `o` asks for of one registration of `sample` with `policy` (one of `policies`):
// ID.fps.pts (FP-net+SHR's 19 FPs), ID.pts (the model's 68 iBUG points) and the mesh
// (ID.obj, ...), in the photo's pixels. Returns the files written.
std::vector<std::string> export_registration(const ExportOptions& o, const Sample& sample,
                                             const RegistrationModel& model, const Trace& trace,
                                             const std::vector<std::string>& policies,
                                             const std::string& policy);

}  // namespace shr::app
