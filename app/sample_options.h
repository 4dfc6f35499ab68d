// The command-line options both executables use to choose a model and a sample pose.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "shr/rendered_sample.h"

namespace shr::app {

struct SampleOptions {
  std::string model = "default";
  std::string landmarks;
  float yaw = SamplePose{}.yaw, pitch = SamplePose{}.pitch, roll = SamplePose{}.roll;

  SamplePose pose() const {
    SamplePose p;
    p.yaw = yaw;
    p.pitch = pitch;
    p.roll = roll;
    return p;
  }
};

inline void add_sample_options(CLI::App& cli, SampleOptions& o) {
  cli.add_option("--model", o.model,
                 "Face model: 'default' (MediaPipe canonical face), a BFM2017/2019 .h5, a "
                 "BFM2009 .mat, or a mesh file (OBJ, PLY, glTF, ...)")
      ->capture_default_str();
  cli.add_option("--landmarks", o.landmarks,
                 "Landmark sidecar JSON (default: NAME.landmarks.json or landmarks.json beside "
                 "the model)");
  cli.add_option("--yaw", o.yaw, "Sample yaw in degrees (> 0 turns to the image's right)")
      ->check(CLI::Range(-90.0f, 90.0f))
      ->capture_default_str();
  cli.add_option("--pitch", o.pitch, "Sample pitch in degrees (> 0 looks down)")
      ->check(CLI::Range(-90.0f, 90.0f))
      ->capture_default_str();
  cli.add_option("--roll", o.roll, "Sample roll in degrees (> 0 counter-clockwise)")
      ->check(CLI::Range(-180.0f, 180.0f))
      ->capture_default_str();
}

}  // namespace shr::app
