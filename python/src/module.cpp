// The Python module `shr`: SHR Studio's engine (shr_core) on NumPy arrays, for putting a
// researcher's own heatmap network in front of SHR without writing files (python/README.md).
// C++ errors arrive as Python's with the same message: std::invalid_argument as ValueError,
// std::runtime_error (a file that does not read, a model that does not load) as RuntimeError.
#include "bindings.h"
#include "shr/common/version.h"

PYBIND11_MODULE(shr, m) {
  namespace python = shr::python;
  m.doc() = "SHR: 3D face model registration under occlusion (SensiblePoints-based Reinforced "
            "Hypothesis Refinement)";
  m.attr("__version__") = shr::shr_version();
  m.attr("version_string") = shr::shr_version_string();
  python::bind_pose(m);
  python::bind_sample(m);
  python::bind_trace(m);
  python::bind_registration(m);
  python::bind_hypothesis(m);
  python::bind_metrics(m);
}
