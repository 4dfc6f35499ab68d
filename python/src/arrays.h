// NumPy arrays in and out of the module. Landmarks are N x 2 arrays of (x, y) rows (C++
// keeps them as 2 x N columns); small arrays are copies, while images and maps are views of
// their buffers (arrays.cpp). Every check raises ValueError naming the argument, the shape
// and dtype it expects and the ones it received.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace shr::python {

namespace py = pybind11;

// "[19, 80, 80] float64"
std::string describe(const py::array& a);

// `value` as a C-contiguous array of `dtype` with `shape` (-1: any extent): a view when it
// is one already, a copy when only its layout differs. Throws py::value_error naming `what`
// when the shape differs, or the dtype (exact: true) or its kind (exact: false: any real
// number converts) does not fit.
py::array checked_array(py::handle value, const char* what, const py::dtype& dtype,
                        const std::vector<py::ssize_t>& shape, bool exact);

// An N x 2 array of (x, y) rows as 2 x N points (n < 0: any N).
Eigen::Matrix2Xf points_in(py::handle value, const char* what, int n = -1);
py::array_t<float> points_out(const Eigen::Matrix2Xf& points);

Eigen::MatrixXf matrix_in(py::handle value, const char* what, int rows, int cols);
py::array_t<float> matrix_out(const Eigen::MatrixXf& m);

Eigen::VectorXf vector_in(py::handle value, const char* what, int n = -1);
py::array_t<float> vector_out(const Eigen::VectorXf& v);

template <size_t N>
std::array<bool, N> bools_in(py::handle value, const char* what) {
  const py::array a = checked_array(value, what, py::dtype::of<bool>(), {static_cast<py::ssize_t>(N)}, false);
  std::array<bool, N> out{};
  const bool* p = static_cast<const bool*>(a.data());
  std::copy(p, p + N, out.begin());
  return out;
}
template <size_t N>
py::array_t<bool> bools_out(const std::array<bool, N>& values) {
  py::array_t<bool> a(static_cast<py::ssize_t>(N));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}
template <size_t N>
py::array_t<float> floats_out(const std::array<float, N>& values) {
  py::array_t<float> a(static_cast<py::ssize_t>(N));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

// An array of `shape` viewing `data`, whose buffer `owner` keeps alive.
py::array view(const py::dtype& dtype, const std::vector<py::ssize_t>& shape, const void* data,
               py::handle owner);
// A Python object holding a reference to `m`'s buffer (an owner for view()).
py::object mat_owner(const cv::Mat& m);

}  // namespace shr::python
