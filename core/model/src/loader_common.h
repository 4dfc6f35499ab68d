// What every face-model loader does last (internal to core).
#pragma once

#include <string>

#include "shr/model/face_model.h"

namespace shr::detail {

// Reads the landmark sidecar (`landmarks`, or the one found beside model.source), scales the
// model by the sidecar's units when `apply_units`, builds the landmark table and validates
// the model. Throws std::runtime_error naming the file.
void finish_model(FaceModel& model, const std::string& landmarks, bool apply_units);

// ".h5" for "Face.H5": loaders dispatch on the extension, whatever its case.
std::string lowercase_extension(const std::string& path);

}  // namespace shr::detail
