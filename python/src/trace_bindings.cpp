// shr.Trace and what it holds (trace.h): everything one registration computed, move by move,
// read-only. Per-move values also come as arrays over the moves (trace.scores, trace.states,
// ...), for plotting and for training.
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.h"
#include "shr/common/nul_free.h"
#include "shr/registration/state_descriptor.h"
#include "shr/registration/trace_io.h"

namespace shr::python {

namespace {

using namespace pybind11::literals;

void bind_scores(py::module_& m) {
  py::class_<AlignmentScore>(m, "Score", "The alignment score s = l1 s1 + l2 s2 + l3 s3 (eq. 1)")
      .def_readonly("s", &AlignmentScore::s)
      .def_readonly("s1", &AlignmentScore::s1, "H_a at the visible FPs")
      .def_readonly("s2", &AlignmentScore::s2, "H_a at the occluded FPs")
      .def_readonly("s3", &AlignmentScore::s3, "H_b's sum along the sampling lines")
      .def("__repr__", [](const AlignmentScore& s) {
        std::ostringstream o;
        o << "Score(s=" << s.s << ", s1=" << s.s1 << ", s2=" << s.s2 << ", s3=" << s.s3 << ")";
        return o.str();
      });
  py::class_<ScoredPose>(m, "ScoredPose", "A hypothesis's pose and score")
      .def_readonly("pose", &ScoredPose::pose)
      .def_readonly("score", &ScoredPose::score)
      .def_readonly("valid", &ScoredPose::valid, "False: too few points, or degenerate ones, to fit a pose")
      .def_readonly("fallback", &ScoredPose::fallback,
                    "FP(All) stands in: fewer than 4 FPs judged visible, or degenerate ones")
      .def_readonly("degenerate", &ScoredPose::degenerate,
                    "True: its points were nearly coplanar or collinear, and it was skipped");
  py::class_<SpInitialisation>(m, "SpInitialisation")
      .def_readonly("method", &SpInitialisation::method, "reprojection, retrieval or detections")
      .def_property_readonly("positions", [](const SpInitialisation& i) { return points_out(i.positions); })
      .def_property_readonly("retrieved",
                             [](const SpInitialisation& i) {
                               py::list out;
                               for (const Eigen::Matrix2Xf& r : i.retrieved) out.append(points_out(r));
                               return out;
                             })
      .def_property_readonly("median", [](const SpInitialisation& i) { return points_out(i.median); })
      .def_readonly("yaw", &SpInitialisation::yaw);
  py::class_<RegisteredShape>(m, "RegisteredShape")
      .def_property_readonly("identity", [](const RegisteredShape& r) { return vector_out(r.identity); })
      .def_property_readonly("expression", [](const RegisteredShape& r) { return vector_out(r.expression); })
      .def_readonly("pose", &RegisteredShape::pose)
      .def_property_readonly("fps", [](const RegisteredShape& r) { return points_out(r.fps); });
}

void bind_move(py::module_& m) {
  py::class_<Move>(m, "Move", "One SP move of the refinement")
      .def_readonly("iteration", &Move::iteration)
      .def_readonly("sp", &Move::sp)
      .def_readonly("step", &Move::step)
      .def_property_readonly("state", [](const Move& v) { return vector_out(v.state); }, "tau before the move (544)")
      .def_property_readonly("probabilities", [](const Move& v) { return floats_out(v.probabilities); },
                             "up, down, left, right")
      .def_property_readonly("action", [](const Move& v) { return std::string(action_name(v.action)); })
      .def_property_readonly("sp_positions", [](const Move& v) { return points_out(v.sp_positions); },
                             "all SPs after the move, N x 2")
      .def_readonly("pose", &Move::pose)
      .def_readonly("score", &Move::score)
      .def_readonly("reward", &Move::reward)
      .def_readonly("skipped", &Move::skipped, "True: its points were degenerate, no pose (s -inf)");
}

// A per-move value over all moves, as one array of `shape` (after the move count) with
// `width` floats a move.
template <typename Fill>
py::array_t<float> over_moves(const Trace& t, std::vector<py::ssize_t> shape, Fill fill) {
  shape.insert(shape.begin(), static_cast<py::ssize_t>(t.moves.size()));
  py::array_t<float> a(shape);
  const py::ssize_t width = t.moves.empty() ? 0 : a.size() / static_cast<py::ssize_t>(t.moves.size());
  for (size_t i = 0; i < t.moves.size(); ++i) fill(t.moves[i], a.mutable_data() + static_cast<py::ssize_t>(i) * width);
  return a;
}

void bind_trace_class(py::module_& m) {
  py::class_<Trace>(m, "Trace", "Everything one registration computed, move by move")
      .def_readonly("sample_id", &Trace::sample_id)
      .def_readonly("policy", &Trace::policy)
      .def_readonly("sp_fps", &Trace::sp_fps, "the FPs the SPs stand for")
      .def_property_readonly("detected_fps", [](const Trace& t) { return points_out(t.detected_fps); },
                             "FP-net's prediction x_a (each map's maximum), 19 x 2")
      .def_property_readonly("visible", [](const Trace& t) { return bools_out(t.visible); },
                             "the visibility decisions")
      .def_property_readonly("occlusion_ratio", [](const Trace& t) { return floats_out(t.occlusion_ratio); })
      .def_property_readonly("f1", [](const Trace& t) { return floats_out(t.f1); })
      .def_property_readonly("f2", [](const Trace& t) { return floats_out(t.f2); })
      .def_readonly("init", &Trace::init)
      .def_readonly("fp_all", &Trace::fp_all, "the baseline FP(All): P from all detected FPs")
      .def_readonly("fp_vis", &Trace::fp_vis, "the baseline FP(Vis): P from the visible ones")
      .def_readonly("initial", &Trace::initial)
      .def_property_readonly(
          "moves",
          [](py::object self) {
            py::list out;
            for (const Move& v : self.cast<const Trace&>().moves)
              out.append(py::cast(&v, py::return_value_policy::reference_internal, self));
            return out;
          },
          "N * T1 * T2 moves (none when the initial hypothesis fell back)")
      .def_readonly("best_move", &Trace::best_move, "index into moves; -1: the initial hypothesis")
      .def_readonly("best", &Trace::best)
      .def_property_readonly("best_sp_positions", [](const Trace& t) { return points_out(best_sp_positions(t)); })
      .def_readonly("shape", &Trace::shape, "with fit_shape=True")
      .def_property_readonly("scores", [](const Trace& t) {
        return over_moves(t, {}, [](const Move& v, float* out) { *out = v.score.s; });
      }, "s of every move")
      .def_property_readonly("score_terms", [](const Trace& t) {
        return over_moves(t, {3}, [](const Move& v, float* out) {
          out[0] = v.score.s1, out[1] = v.score.s2, out[2] = v.score.s3;
        });
      }, "s1, s2, s3 of every move")
      .def_property_readonly("rewards", [](const Trace& t) {
        return over_moves(t, {}, [](const Move& v, float* out) { *out = v.reward; });
      })
      .def_property_readonly("states", [](const Trace& t) {
        const Eigen::Index n = t.moves.empty() ? kStateSize : t.moves.front().state.size();
        return over_moves(t, {n}, [n](const Move& v, float* out) {
          if (v.state.size() != n) throw py::value_error("states: the moves' states differ in length");
          std::copy(v.state.data(), v.state.data() + n, out);
        });
      }, "tau before every move (moves x 544)")
      .def_property_readonly("probabilities", [](const Trace& t) {
        return over_moves(t, {kNumActions}, [](const Move& v, float* out) {
          std::copy(v.probabilities.begin(), v.probabilities.end(), out);
        });
      })
      .def_property_readonly("actions", [](const Trace& t) {
        py::list out;
        for (const Move& v : t.moves) out.append(action_name(v.action));
        return out;
      })
      .def("__len__", [](const Trace& t) { return t.moves.size(); })
      .def("__repr__", [](const Trace& t) {
        std::ostringstream o;
        o << "Trace('" << t.sample_id << "', " << t.policy << ", " << t.moves.size() << " moves, best s "
          << t.best.score.s << ")";
        return o.str();
      });
}

}  // namespace

void bind_trace(py::module_& m) {
  bind_scores(m);
  bind_move(m);
  bind_trace_class(m);
  m.def(
      "read_trace", [](const std::string& path) { return read_trace(nul_free("path", path)); }, "path"_a,
      "Reads a trace written by shr register --trace");
  m.def(
      "write_trace", [](const std::string& path, const Trace& t) { write_trace(nul_free("path", path), t); },
      "path"_a, "trace"_a);
}

}  // namespace shr::python
