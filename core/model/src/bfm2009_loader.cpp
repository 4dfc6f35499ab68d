// BFM2009 01_MorphableModel.mat, read through matio (MATLAB v4, v5 and v7.3 files) in a child
// process: matio reads v7.3 files through Debian's libhdf5 1.10, which crashes on crafted
// files (shr/common/child_process.h).
#include <matio.h>

#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "loader_common.h"
#include "shr/common/limits.h"
#include "shr/model/face_model_io.h"

namespace shr {

namespace {

using detail::ArrayBundle;
using MatFile = std::unique_ptr<mat_t, decltype(&Mat_Close)>;
using MatVar = std::unique_ptr<matvar_t, decltype(&Mat_VarFree)>;

// The shapes a model's variables must have together: shapeMU 3Nx1, shapePC 3NxK, shapeEV Kx1,
// tl Mx3, texMU 3Nx1 or absent (0x0). Checked twice with one message: on the shapes the file
// declares, before any values are read (a small compressed file may declare hundreds of
// megabytes), and on what the child process sent back.
struct Shape {
  size_t rows = 0, cols = 0;
};
struct Shapes {
  Shape mu, pc, ev, tl, tex;
};

std::string shape_text(const Shape& s) { return std::to_string(s.rows) + "x" + std::to_string(s.cols); }

void check_shapes(const std::string& path, const Shapes& s) {
  if (s.mu.cols != 1 || s.mu.rows == 0 || s.mu.rows % 3 != 0)
    throw std::runtime_error(path + ": 'shapeMU' is " + shape_text(s.mu) + ", expected 3Nx1");
  if (s.ev.cols != 1 || s.pc.rows != s.mu.rows || s.pc.cols != s.ev.rows)
    throw std::runtime_error(path + ": 'shapePC' is " + shape_text(s.pc) + " and 'shapeEV' is " +
                             shape_text(s.ev) + ", expected " + std::to_string(s.mu.rows) +
                             "xK and Kx1");
  if (s.tl.cols != 3 || s.tl.rows == 0)
    throw std::runtime_error(path + ": 'tl' is " + shape_text(s.tl) + ", expected Mx3");
  if (s.tex.rows * s.tex.cols > 0 && (s.tex.rows != s.mu.rows || s.tex.cols != 1))
    throw std::runtime_error(path + ": 'texMU' is " + shape_text(s.tex) + ", expected " +
                             std::to_string(s.mu.rows) + "x1");
}

// A variable's declared shape (0x0 when an optional one is absent), from its header alone.
Shape declared_shape(mat_t* mat, const std::string& path, const char* name, bool required) {
  const MatVar info(Mat_VarReadInfo(mat, name), Mat_VarFree);
  if (!info) {
    if (required) throw std::runtime_error(path + ": missing variable '" + name + "'");
    return {};
  }
  if (info->rank != 2)
    throw std::runtime_error(path + ": variable '" + name + "' is not a real numeric matrix");
  return {info->dims[0], info->dims[1]};
}

// A numeric 2-D variable as a column-major double matrix (MATLAB's own order).
Eigen::MatrixXd read_matrix(mat_t* mat, const std::string& path, const char* name, bool required) {
  // The declared dimensions first, so that a huge one is refused before matio allocates it.
  if (MatVar info(Mat_VarReadInfo(mat, name), Mat_VarFree); info && info->rank == 2) {
    const size_t rows = info->dims[0], cols = info->dims[1];
    if (cols > 0 && rows > limits::kMaxArrayElements / cols)
      throw std::runtime_error(path + ": variable '" + name + "' is " + std::to_string(rows) + "x" +
                               std::to_string(cols) + ", more than the " +
                               std::to_string(limits::kMaxArrayElements) + " values a variable may hold");
  }
  MatVar var(Mat_VarRead(mat, name), Mat_VarFree);
  if (!var) {
    if (required) throw std::runtime_error(path + ": missing variable '" + name + "'");
    return {};
  }
  if (var->rank != 2 || var->isComplex || var->class_type == MAT_C_CHAR ||
      var->class_type == MAT_C_CELL || var->class_type == MAT_C_STRUCT || !var->data) {
    throw std::runtime_error(path + ": variable '" + name + "' is not a real numeric matrix");
  }
  const Eigen::Index rows = static_cast<Eigen::Index>(var->dims[0]);
  const Eigen::Index cols = static_cast<Eigen::Index>(var->dims[1]);
  Eigen::MatrixXd m(rows, cols);
  auto copy = [&](const auto* data) {
    for (Eigen::Index i = 0; i < rows * cols; ++i) m.data()[i] = static_cast<double>(data[i]);
  };
  switch (var->class_type) {
    case MAT_C_DOUBLE:
      copy(static_cast<const double*>(var->data));
      break;
    case MAT_C_SINGLE:
      copy(static_cast<const float*>(var->data));
      break;
    case MAT_C_INT32:
      copy(static_cast<const int32_t*>(var->data));
      break;
    case MAT_C_UINT32:
      copy(static_cast<const uint32_t*>(var->data));
      break;
    case MAT_C_INT16:
      copy(static_cast<const int16_t*>(var->data));
      break;
    case MAT_C_UINT16:
      copy(static_cast<const uint16_t*>(var->data));
      break;
    case MAT_C_UINT8:
      copy(static_cast<const uint8_t*>(var->data));
      break;
    default:
      throw std::runtime_error(path + ": variable '" + name + "' has an unsupported type");
  }
  return m;
}

// Everything that calls matio, run in the child process: the variables a model is built from,
// column-major (an optional one the file lacks is 0x0).
ArrayBundle read_variables(const std::string& path) {
  MatFile mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY), Mat_Close);
  if (!mat) throw std::runtime_error(path + ": not a MATLAB .mat file matio can read");
  const auto declared = [&](const char* name) { return declared_shape(mat.get(), path, name, true); };
  check_shapes(path, {declared("shapeMU"), declared("shapePC"), declared("shapeEV"), declared("tl"),
                      declared_shape(mat.get(), path, "texMU", false)});
  ArrayBundle out(std::filesystem::file_size(path));
  for (const std::string name : {"shapeMU", "shapePC", "shapeEV", "tl", "texMU"}) {
    const Eigen::MatrixXd m = read_matrix(mat.get(), path, name.c_str(), name != "texMU");
    const std::vector<uint64_t> dims{static_cast<uint64_t>(m.rows()), static_cast<uint64_t>(m.cols())};
    std::copy_n(m.data(), m.size(), out.add<double>(name, dims));
  }
  return out;
}

// The rest runs in the parent, on what the child read.

Eigen::MatrixXd matrix(const ArrayBundle& arrays, const std::string& path, const char* name) {
  std::vector<uint64_t> dims;
  std::vector<double> values = arrays.get<double>(name, dims);
  if (dims.size() != 2)
    throw std::runtime_error(path + ": the reader's result is malformed ('" + name + "' is not a matrix)");
  return Eigen::Map<Eigen::MatrixXd>(values.data(), dims[0], dims[1]);
}

Shape shape_of(const Eigen::MatrixXd& m) { return {static_cast<size_t>(m.rows()), static_cast<size_t>(m.cols())}; }

}  // namespace

FaceModel load_bfm2009(const std::string& path, const std::string& landmarks) {
  const ArrayBundle arrays =
      detail::read_in_child_process(path, "matio", [&] { return read_variables(path); });
  const Eigen::MatrixXd mu = matrix(arrays, path, "shapeMU"), pc = matrix(arrays, path, "shapePC"),
                        ev = matrix(arrays, path, "shapeEV"), tl = matrix(arrays, path, "tl"),
                        tex = matrix(arrays, path, "texMU");
  check_shapes(path, {shape_of(mu), shape_of(pc), shape_of(ev), shape_of(tl), shape_of(tex)});
  const Eigen::Index n = mu.rows() / 3;
  if ((tl.array() != tl.array().floor()).any()) {
    throw std::runtime_error(path + ": 'tl' holds a vertex index that is not a whole number");
  }
  if (tl.minCoeff() < 1 || tl.maxCoeff() > static_cast<double>(n)) {
    throw std::runtime_error(path + ": 'tl' holds a vertex index outside [1, " + std::to_string(n) +
                             "] (it is 1-based)");
  }

  FaceModel model;
  model.name = "BFM2009 (" + path + ")";
  model.source = path;
  model.mean = Eigen::Map<const Eigen::Matrix3Xd>(mu.data(), 3, n).cast<float>();
  model.triangles = (tl.transpose().array() - 1.0).matrix().cast<int>();
  // shapeEV holds standard deviations; the model keeps variances (face_model.h).
  model.identity = LinearBasis{pc.cast<float>(), ev.col(0).array().square().cast<float>(), {}};

  if (tex.size() > 0) {
    model.color = (Eigen::Map<const Eigen::Matrix3Xd>(tex.data(), 3, n) / 255.0).cast<float>();
  }
  detail::finish_model(model, landmarks, false);
  return model;
}

}  // namespace shr
