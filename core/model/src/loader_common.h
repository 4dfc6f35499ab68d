// What the face-model loaders share (internal to core).
#pragma once

#include <functional>
#include <string>

#include "array_bundle.h"
#include "shr/model/face_model.h"

namespace shr::detail {

// Reads the landmark sidecar (`landmarks`, or the one found beside model.source), scales the
// model by the sidecar's units when `apply_units`, builds the landmark table and validates
// the model. Throws std::runtime_error naming the file.
void finish_model(FaceModel& model, const std::string& landmarks, bool apply_units);

// Runs `read`, which reads `path` through `library` (everything that calls the library), in a
// child process (shr/common/child_process.h), and returns the arrays it read. A crash of the
// library on a crafted file is std::runtime_error "PATH: the HDF5 library crashed reading the
// file (signal 11, segmentation fault): the file is corrupt or not a model"; `read`'s own
// errors pass through.
ArrayBundle read_in_child_process(const std::string& path, const std::string& library,
                                  const std::function<ArrayBundle()>& read);

// ".h5" for "Face.H5": loaders dispatch on the extension, whatever its case.
std::string lowercase_extension(const std::string& path);

}  // namespace shr::detail
