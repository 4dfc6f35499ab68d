// The command-line options that choose a face model, shared by shr and shr-studio.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace shr::app {

struct ModelOptions {
  std::string model = "default";
  std::string landmarks;
};

inline void add_model_options(CLI::App& cli, ModelOptions& o) {
  cli.add_option("--model", o.model,
                 "Face model: 'default' (MediaPipe canonical face), a BFM2017/2019 .h5, a "
                 "BFM2009 .mat, or a mesh file (OBJ, PLY, glTF, ...)")
      ->capture_default_str();
  cli.add_option("--landmarks", o.landmarks,
                 "Landmark sidecar JSON (default: NAME.landmarks.json or landmarks.json beside "
                 "the model)");
}

}  // namespace shr::app
