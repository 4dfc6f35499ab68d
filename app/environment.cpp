#include "environment.h"

#include <cstdio>
#include <functional>
#include <vector>

#include "shr/baselines/dlib_landmarks.h"
#include "shr/common/asset_dir.h"
#include "shr/data/face_detection.h"
#include "shr/data/sample_io.h"

namespace shr::app {

namespace {

struct Variable {
  const char* name;
  const char* meaning;
  std::function<std::string()> now;  // the value in effect; null: none to show
};

const std::vector<Variable>& variables() {
  static const std::vector<Variable> list{
      {"SHR_ASSET_DIR", "the shipped models, networks and tables", asset_dir},
      {"SHR_PLUGIN_DIR", "searched first for the torch plugin libshr_torch.so", nullptr},
      {"SHR_MEDIAPIPE_DIR", "the default face model's package (@mediapipe/face_mesh)", nullptr},
      {"SHR_DEPS_DIR", "where scripts/setup.sh installs it (else XDG_CACHE_HOME or HOME/.cache, /shr-studio)", nullptr},
      {"SHR_FACE_CASCADE", "the Haar cascade of --face-detector haar", default_face_cascade},
      {"SHR_DLIB_PREDICTOR", "dlib's 68-point shape predictor", default_dlib_predictor},
      {kAllowOutsidePaths, "1: a dataset entry may name files outside its folder", nullptr},
      {"OMP_WAIT_POLICY", "libtorch's idle OpenMP threads (passive unless set)", nullptr},
      {"RANK, WORLD_SIZE", "a training's rank and processes (else SLURM_PROCID, SLURM_NTASKS)", nullptr},
      {"MASTER_ADDR, MASTER_PORT", "where rank 0 meets the others (127.0.0.1, 29500)", nullptr},
      {"GLOO_SOCKET_IFNAME", "the network interface the ranks' connections use", nullptr},
      {"SHR_DIST_TIMEOUT", "seconds a rank waits for the others (600)", nullptr},
  };
  return list;
}

}  // namespace

std::string environment_help() {
  std::string text = "Environment:\n";
  for (const Variable& v : variables()) {
    char line[512];
    std::snprintf(line, sizeof line, "  %-24s %s", v.name, v.meaning);
    text += line;
    if (v.now) text += " (now: " + v.now() + ")";
    text += "\n";
  }
  return text;
}

}  // namespace shr::app
