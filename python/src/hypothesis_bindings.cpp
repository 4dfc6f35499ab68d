// One hypothesis of a sample as the refinement sees it: its score from SP positions
// (refinement.h's score_hypothesis), its state tau and projected landmarks from a pose
// (state_descriptor.h, hypothesis.h). Methods of shr.Registration, and functions that set
// one up from keyword settings.
#include <pybind11/stl.h>

#include "bindings.h"
#include "shr/registration/refinement.h"
#include "shr/registration/state_descriptor.h"

namespace shr::python {

namespace {

using namespace pybind11::literals;

// What a hypothesis of a sample is scored and described with: the model the sample is
// registered with, the blurred maps, and the visibility decisions (the registration's own
// unless `visible` gives them).
struct HypothesisContext {
  RegistrationModel model;
  ScoreMaps maps;
  std::array<bool, kNumFPs> visible;
};

HypothesisContext context(const RegistrationSetup& setup, const PySample& s, py::handle visible) {
  const ConfidenceMaps& fp = fp_maps_of(s);
  std::optional<std::array<bool, kNumFPs>> given;  // checked before the model loads
  if (!visible.is_none()) given = bools_in<kNumFPs>(visible, "visible");
  return {setup.model_for(s.sample), ScoreMaps::from(s.sample, setup.settings().params.blur),
          given ? *given : infer_visibility(setup.visibility_for(s.sample), fp).visible};
}

ScoredPose score(const RegistrationSetup& setup, const PySample& s, py::handle sp_positions,
                 py::handle visible, py::handle fit_with) {
  const RefinementParams& p = setup.settings().params;
  const Eigen::Matrix2Xf sps = points_in(sp_positions, "sp_positions", static_cast<int>(p.sp_fps.size()));
  std::optional<std::array<bool, kNumFPs>> fit;
  if (!fit_with.is_none()) fit = bools_in<kNumFPs>(fit_with, "fit_with");
  const HypothesisContext c = context(setup, s, visible);
  const Eigen::Matrix2Xf detected = detected_fps(fp_maps_of(s));
  return score_hypothesis(c.model, c.maps, {p.sp_fps, sps, detected, fit ? *fit : c.visible, c.visible}, p.weights);
}

py::array_t<float> state(const RegistrationSetup& setup, const PySample& s, const WeakPerspective& pose,
                         py::handle visible) {
  const HypothesisContext c = context(setup, s, visible);
  return vector_out(state_descriptor(c.maps, project_hypothesis(c.model, pose), c.visible));
}

py::tuple project(const RegistrationSetup& setup, const PySample& s, const WeakPerspective& pose) {
  const Hypothesis h = project_hypothesis(setup.model_for(s.sample), pose);
  return py::make_tuple(points_out(h.fps), points_out(h.nfps));
}

RegistrationSetup setup_from(const py::kwargs& settings) { return RegistrationSetup(settings_from(settings), {}); }

constexpr const char* kScoreDoc =
    "The hypothesis the SPs at sp_positions (N x 2, for the FPs `sps`) and the fit_with FPs at "
    "their detections give (default: those judged visible), scored with the visible split "
    "(default: the visibility decisions): a ScoredPose";
constexpr const char* kStateDoc = "tau of the hypothesis with this pose: 544 values (state_descriptor.h)";
constexpr const char* kProjectDoc = "The pose's projected FPs (19 x 2) and NFPs (21 x 2)";

}  // namespace

void bind_hypothesis(py::module_& m) {
  py::class_<RegistrationSetup> c = py::reinterpret_borrow<py::class_<RegistrationSetup>>(m.attr("Registration"));
  c.def("score", &score, "sample"_a, "sp_positions"_a, "visible"_a = py::none(), "fit_with"_a = py::none(), kScoreDoc)
      .def("state", &state, "sample"_a, "pose"_a, "visible"_a = py::none(), kStateDoc)
      .def("project", &project, "sample"_a, "pose"_a, kProjectDoc);
  m.def(
      "score",
      [](const PySample& s, py::handle sp_positions, py::handle visible, py::handle fit_with,
         const py::kwargs& settings) { return score(setup_from(settings), s, sp_positions, visible, fit_with); },
      "sample"_a, "sp_positions"_a, "visible"_a = py::none(), "fit_with"_a = py::none(), kScoreDoc);
  m.def(
      "state",
      [](const PySample& s, const WeakPerspective& pose, py::handle visible, const py::kwargs& settings) {
        return state(setup_from(settings), s, pose, visible);
      },
      "sample"_a, "pose"_a, "visible"_a = py::none(), kStateDoc);
  m.def(
      "project",
      [](const PySample& s, const WeakPerspective& pose, const py::kwargs& settings) {
        return project(setup_from(settings), s, pose);
      },
      "sample"_a, "pose"_a, kProjectDoc);
}

}  // namespace shr::python
