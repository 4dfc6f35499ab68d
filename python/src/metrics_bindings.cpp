// Errors against ground truth over omega (metrics.h): NME of any landmarks, NRME of a pose.
#include "bindings.h"
#include "shr/evaluation/metrics.h"

namespace shr::python {

using namespace pybind11::literals;

void bind_metrics(py::module_& m) {
  m.def(
      "nme",
      [](py::handle predicted, py::handle truth, float omega) {
        const Eigen::Matrix2Xf p = points_in(predicted, "predicted");
        return nme(p, points_in(truth, "truth", static_cast<int>(p.cols())), omega);
      },
      "predicted"_a, "truth"_a, "omega"_a, "Mean point-to-point distance of N x 2 points over omega");
  m.def(
      "point_errors",
      [](py::handle predicted, py::handle truth, float omega) {
        const Eigen::Matrix2Xf p = points_in(predicted, "predicted");
        return vector_out(point_errors(p, points_in(truth, "truth", static_cast<int>(p.cols())), omega));
      },
      "predicted"_a, "truth"_a, "omega"_a, "Each point's distance to its truth over omega");
  m.def(
      "nrme",
      [](const PySample& s, const WeakPerspective& pose, const py::kwargs& settings) {
        if (!s.sample.truth) throw py::value_error("sample '" + s.sample.id + "' has no truth");
        const RegistrationSetup setup(settings_from(settings), {});
        return nrme(setup.model_for(s.sample), pose, *s.sample.truth, s.sample.omega());
      },
      "sample"_a, "pose"_a,
      "The paper's NRME: the 38 projected model landmarks against the sample's truth, over omega "
      "(the model by the registration's rule; settings: model, generic)");
}

}  // namespace shr::python
