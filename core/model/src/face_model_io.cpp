#include "shr/model/face_model_io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "loader_common.h"
#include "shr/common/child_process.h"
#include "shr/common/input_file.h"
#include "shr/common/limits.h"
#include "shr/model/landmark_sidecar.h"
#include "shr/model/mediapipe_face.h"

namespace shr {

namespace detail {

void finish_model(FaceModel& model, const std::string& landmarks, bool apply_units) {
  const std::string sidecar_path =
      landmarks.empty() ? find_landmark_sidecar(model.source) : landmarks;
  if (sidecar_path.empty()) {
    throw std::runtime_error(model.source +
                             ": no landmark file; put NAME.landmarks.json or landmarks.json "
                             "beside it, or name one with --landmarks (see README)");
  }
  const LandmarkSidecar sidecar = read_landmark_sidecar(sidecar_path);
  if (apply_units && sidecar.units_to_mm != 1.0f) model.mean *= sidecar.units_to_mm;
  try {
    model.landmarks =
        make_landmark_table(sidecar.ibug68, model.mean, sidecar.jaw_right, sidecar.jaw_left);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(sidecar_path + ": " + e.what());
  }
  try {
    model.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
}

ArrayBundle read_in_child_process(const std::string& path, const std::string& library,
                                  const std::function<ArrayBundle()>& read) {
  try {
    return ArrayBundle::parse(run_in_child_process(path, [&] { return read().bytes(); }), path);
  } catch (const ChildProcessDied& e) {
    throw std::runtime_error(path + ": " + library + " crashed reading the file (" + e.cause() +
                             "): the file is corrupt or not a model");
  }
}

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace detail

FaceModel load_face_model(const std::string& path, const std::string& landmarks) {
  if (path.empty() || path == "default") return load_default_face();
  if (!check_input_file(path, limits::kMaxModelFileBytes, "a face model file"))
    throw std::runtime_error(path + ": no such file");
  const std::string ext = detail::lowercase_extension(path);
  if (ext == ".h5" || ext == ".hdf5") return load_bfm2017(path, landmarks);
  if (ext == ".mat") return load_bfm2009(path, landmarks);
  return load_mesh(path, landmarks);
}

}  // namespace shr
