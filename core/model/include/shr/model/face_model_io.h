// Loading face models. Every loader normalises units and axes (face_model.h), builds the
// landmark table, validates the result, and throws std::runtime_error with a message that
// names the file and the field when anything is missing, malformed or inconsistent.
#pragma once

#include <string>

#include "shr/model/face_model.h"

namespace shr {

// Dispatches on the path: "default" (or empty) -> the built-in MediaPipe face; *.h5 ->
// BFM2017/2019; *.mat -> BFM2009; anything else -> a mesh through assimp. `landmarks` names
// the sidecar (landmark_sidecar.h); when empty, the one beside the model file is used.
FaceModel load_face_model(const std::string& path, const std::string& landmarks = {});

// BFM2017/2019 (HDF5): shape/{model/{mean,pcaBasis,pcaVariance},representer/cells}, optional
// expression/ (same layout, zero mean) and color/ groups; millimetres as stored.
FaceModel load_bfm2017(const std::string& path, const std::string& landmarks);

// BFM2009 01_MorphableModel.mat (MATLAB v5/v7.3 through matio): shapeMU (3N x 1, mm),
// shapePC (3N x K), shapeEV (K x 1, standard deviations), tl (M x 3, 1-based), texMU
// (3N x 1, 0-255).
FaceModel load_bfm2009(const std::string& path, const std::string& landmarks);

// Any mesh file assimp reads (OBJ, PLY, glTF, ...): its first mesh, as a fixed shape.
// The sidecar's "units" field converts to millimetres.
FaceModel load_mesh(const std::string& path, const std::string& landmarks);

}  // namespace shr
