// The module's parts, one per concept; module.cpp puts them together in this order (a part
// uses the classes of the parts before it).
#pragma once

#include "arrays.h"
#include "shr/data/sample.h"
#include "shr/registration/registration_setup.h"

namespace shr::python {

// A Sample as Python holds it: the C++ sample, and the NumPy arrays its image and maps view
// (given from Python, taken without a copy), kept alive while it views them; null where the
// sample owns its pixels.
struct PySample {
  Sample sample;
  py::object image_base, fp_base, nfp_base;
};

// The sample's H_a; throws ValueError when it has none.
const ConfidenceMaps& fp_maps_of(const PySample& s);

// What a registration is set up with, from keyword arguments (model=, policy_file=, seed=,
// iterations=, ...: registration_bindings.cpp names them all); throws TypeError naming an
// unknown one or a value of the wrong type, ValueError naming one outside its range.
RegistrationSettings settings_from(const py::kwargs& settings);

void bind_pose(py::module_& m);          // Pose (WeakPerspective)
void bind_sample(py::module_& m);        // Sample, Truth, read_sample, write_sample
void bind_trace(py::module_& m);         // Score, ScoredPose, Move, Trace, read/write_trace
void bind_registration(py::module_& m);  // Registration, register, visibility
void bind_hypothesis(py::module_& m);    // score, state, project of one hypothesis
void bind_metrics(py::module_& m);       // nme, nrme, point_errors

}  // namespace shr::python
