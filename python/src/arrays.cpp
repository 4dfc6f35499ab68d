#include "arrays.h"

#include <memory>

namespace shr::python {

namespace {

std::string shape_text(const std::vector<py::ssize_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i)
    s += (i ? ", " : "") + (shape[i] < 0 ? std::string("N") : std::to_string(shape[i]));
  return s + "]";
}

std::string dtype_name(const py::dtype& d) { return py::str(py::handle(d)).cast<std::string>(); }

bool is_real(char kind) { return kind == 'b' || kind == 'i' || kind == 'u' || kind == 'f'; }

}  // namespace

std::string describe(const py::array& a) {
  return shape_text({a.shape(), a.shape() + a.ndim()}) + " " + dtype_name(a.dtype());
}

py::array checked_array(py::handle value, const char* what, const py::dtype& dtype,
                        const std::vector<py::ssize_t>& shape, bool exact) {
  const py::array a = py::array::ensure(value);
  const auto fail = [&](const std::string& got) {
    throw py::value_error(std::string(what) + ": expected an array of shape " + shape_text(shape) +
                          " and dtype " + (exact ? dtype_name(dtype) : "of real numbers") +
                          ", got " + got);
  };
  if (!a) fail(py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>());
  bool fits = exact ? a.dtype().num() == dtype.num() : is_real(a.dtype().kind());
  fits = fits && a.ndim() == static_cast<py::ssize_t>(shape.size());
  for (size_t i = 0; fits && i < shape.size(); ++i) fits = shape[i] < 0 || a.shape(i) == shape[i];
  if (!fits) fail(describe(a));
  // The same array when it is C-contiguous in `dtype` already (no copy), else a converted copy.
  return py::module_::import("numpy").attr("ascontiguousarray")(a, dtype);
}

Eigen::Matrix2Xf points_in(py::handle value, const char* what, int n) {
  const py::array_t<float> a = checked_array(value, what, py::dtype::of<float>(), {n, 2}, false);
  // C-order N x 2 rows are the column-major 2 x N columns.
  return Eigen::Map<const Eigen::Matrix2Xf>(a.data(), 2, a.shape(0));
}

py::array_t<float> points_out(const Eigen::Matrix2Xf& points) {
  py::array_t<float> a({static_cast<py::ssize_t>(points.cols()), py::ssize_t{2}});
  Eigen::Map<Eigen::Matrix2Xf>(a.mutable_data(), 2, points.cols()) = points;
  return a;
}

Eigen::MatrixXf matrix_in(py::handle value, const char* what, int rows, int cols) {
  const py::array_t<float> a = checked_array(value, what, py::dtype::of<float>(), {rows, cols}, false);
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(a.data(), a.shape(0), a.shape(1));
}

py::array_t<float> matrix_out(const Eigen::MatrixXf& m) {
  py::array_t<float> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<RowMajor>(a.mutable_data(), m.rows(), m.cols()) = m;
  return a;
}

Eigen::VectorXf vector_in(py::handle value, const char* what, int n) {
  const py::array_t<float> a = checked_array(value, what, py::dtype::of<float>(), {n}, false);
  return Eigen::Map<const Eigen::VectorXf>(a.data(), a.shape(0));
}

py::array_t<float> vector_out(const Eigen::VectorXf& v) {
  py::array_t<float> a(static_cast<py::ssize_t>(v.size()));
  Eigen::Map<Eigen::VectorXf>(a.mutable_data(), v.size()) = v;
  return a;
}

py::array view(const py::dtype& dtype, const std::vector<py::ssize_t>& shape, const void* data,
               py::handle owner) {
  return py::array(dtype, shape, {}, data, owner);
}

py::object mat_owner(const cv::Mat& m) {
  // A cv::Mat header shares its buffer's reference count: the capsule keeps the buffer alive.
  return py::capsule(new cv::Mat(m), [](void* p) { delete static_cast<cv::Mat*>(p); });
}

}  // namespace shr::python
