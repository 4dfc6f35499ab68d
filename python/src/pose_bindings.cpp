// shr.Pose: the weak-perspective camera P = [s R_{1,2} | t] (weak_perspective.h), model
// millimetres to image pixels; angles in degrees with the conventions of weak_perspective.h.
#include <pybind11/eigen.h>

#include <sstream>

#include "bindings.h"
#include "shr/model/weak_perspective.h"

namespace shr::python {

void bind_pose(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<WeakPerspective>(m, "Pose", "A weak-perspective camera: x = s R[:2] y + t (image pixels)")
      .def(py::init([](float scale, py::handle rotation, py::handle translation) {
             WeakPerspective p;
             p.scale = scale;
             p.rotation = matrix_in(rotation, "rotation", 3, 3);
             p.translation = vector_in(translation, "translation", 2);
             return p;
           }),
           "scale"_a = 1.0f, "rotation"_a = Eigen::Matrix3f::Identity(),
           "translation"_a = Eigen::Vector2f::Zero())
      .def_static("from_angles",
                  [](float scale, float yaw, float pitch, float roll, py::handle translation) {
                    return WeakPerspective::from_angles(scale, yaw, pitch, roll,
                                                        vector_in(translation, "translation", 2));
                  },
                  "scale"_a, "yaw"_a, "pitch"_a, "roll"_a, "translation"_a)
      .def_readwrite("scale", &WeakPerspective::scale, "pixels per millimetre")
      .def_property(
          "rotation", [](const WeakPerspective& p) { return matrix_out(p.rotation); },
          [](WeakPerspective& p, py::handle r) { p.rotation = matrix_in(r, "rotation", 3, 3); })
      .def_property(
          "translation", [](const WeakPerspective& p) { return vector_out(p.translation); },
          [](WeakPerspective& p, py::handle t) { p.translation = vector_in(t, "translation", 2); })
      .def_property_readonly("yaw", [](const WeakPerspective& p) { return p.angles()[0]; })
      .def_property_readonly("pitch", [](const WeakPerspective& p) { return p.angles()[1]; })
      .def_property_readonly("roll", [](const WeakPerspective& p) { return p.angles()[2]; })
      .def_property_readonly("matrix", [](const WeakPerspective& p) { return matrix_out(p.matrix()); },
                             "P, 2 x 4")
      .def(
          "project",
          [](const WeakPerspective& p, py::handle points) {
            const Eigen::MatrixXf rows = matrix_in(points, "points", -1, 3);
            return points_out(p.project(rows.transpose()));
          },
          "points"_a, "N x 3 model points (millimetres) to N x 2 image points")
      .def("__repr__", [](const WeakPerspective& p) {
        const Eigen::Vector3f a = p.angles();
        std::ostringstream s;
        s << "Pose(scale=" << p.scale << ", yaw=" << a[0] << ", pitch=" << a[1] << ", roll=" << a[2]
          << ", translation=(" << p.translation.x() << ", " << p.translation.y() << "))";
        return s.str();
      });
}

}  // namespace shr::python
