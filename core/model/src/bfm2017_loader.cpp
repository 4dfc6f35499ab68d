// BFM2017/2019 model files (HDF5), read through HDF5's C API in a child process: Debian's
// libhdf5 1.10 crashes on crafted files (shr/common/child_process.h).
#include <hdf5.h>

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "loader_common.h"
#include "shr/common/limits.h"
#include "shr/model/face_model_io.h"

namespace shr {

namespace {

using detail::ArrayBundle;

std::string dims_text(const std::vector<uint64_t>& dims) {
  std::string s;
  for (size_t i = 0; i < dims.size(); ++i) s += (i ? "x" : "") + std::to_string(dims[i]);
  return s.empty() ? "a scalar" : s;
}

// An HDF5 identifier closed by its own function when it goes out of scope.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

class H5Reader {
 public:
  explicit H5Reader(const std::string& path) : path_(path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // we report errors ourselves
    if (H5Fis_hdf5(path.c_str()) <= 0) {
      throw std::runtime_error(path + ": not an HDF5 file");
    }
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file_ < 0) throw std::runtime_error(path + ": cannot open the HDF5 file");
  }
  ~H5Reader() { H5Fclose(file_); }
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  bool has(const std::string& name) const {
    // H5Lexists needs every intermediate group to exist, so walk the path.
    std::string prefix;
    size_t start = 0;
    while (start < name.size()) {
      const size_t slash = name.find('/', start);
      prefix = name.substr(0, slash);
      if (H5Lexists(file_, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
      if (slash == std::string::npos) break;
      start = slash + 1;
    }
    return true;
  }

  // Reads a dataset into `out` as row-major values of type T, with its dimensions.
  template <typename T>
  void read(const std::string& name, ArrayBundle& out) const {
    if (!has(name)) throw std::runtime_error(path_ + ": missing dataset '" + name + "'");
    Handle set{H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose};
    if (set.id < 0) throw std::runtime_error(path_ + ": '" + name + "' is not a dataset");
    Handle space{H5Dget_space(set.id), H5Sclose};
    const int rank = H5Sget_simple_extent_ndims(space.id);
    if (rank < 0 || rank > 2) {
      throw std::runtime_error(path_ + ": dataset '" + name + "' has rank " + std::to_string(rank) +
                               ", expected 0, 1 or 2");
    }
    std::vector<hsize_t> extent(rank, 0);
    H5Sget_simple_extent_dims(space.id, extent.data(), nullptr);
    const std::vector<uint64_t> dims(extent.begin(), extent.end());
    hsize_t count = 1;
    for (hsize_t d : dims) {
      // Checked as it is formed, before anything is allocated: a huge declared basis must
      // not wrap, nor become a std::bad_alloc that names no file.
      if (d > 0 && count > limits::kMaxArrayElements / d)
        throw std::runtime_error(path_ + ": dataset '" + name + "' declares " + dims_text(dims) +
                                 " values, more than the " + std::to_string(limits::kMaxArrayElements) +
                                 " a dataset may hold");
      count *= d;
    }
    T* values = out.add<T>(name, dims);
    const hid_t type = std::is_same_v<T, float> ? H5T_NATIVE_FLOAT : H5T_NATIVE_INT;
    if (count > 0 && H5Dread(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) < 0) {
      throw std::runtime_error(path_ + ": dataset '" + name + "' is not numeric or is corrupt");
    }
  }

  std::string string_attribute(const std::string& object, const char* attribute) const {
    if (!has(object) || H5Aexists_by_name(file_, object.c_str(), attribute, H5P_DEFAULT) <= 0) {
      return {};
    }
    Handle attr{H5Aopen_by_name(file_, object.c_str(), attribute, H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose};
    Handle type{H5Aget_type(attr.id), H5Tclose};
    if (H5Tget_class(type.id) != H5T_STRING) return {};
    if (H5Tis_variable_str(type.id) > 0) {
      Handle mem{H5Tcopy(H5T_C_S1), H5Tclose};
      H5Tset_size(mem.id, H5T_VARIABLE);
      H5Tset_cset(mem.id, H5Tget_cset(type.id));  // h5py writes UTF-8; HDF5 won't convert
      char* text = nullptr;
      if (H5Aread(attr.id, mem.id, &text) < 0 || !text) return {};
      std::string s(text);
      H5free_memory(text);
      return s;
    }
    std::string s(H5Tget_size(type.id), '\0');
    if (H5Aread(attr.id, type.id, s.data()) < 0) return {};
    return s.substr(0, s.find('\0'));
  }

 private:
  std::string path_;
  hid_t file_ = -1;
};

void read_basis_datasets(const H5Reader& h5, const std::string& group, ArrayBundle& out) {
  for (const char* name : {"/model/mean", "/model/pcaBasis", "/model/pcaVariance"})
    h5.read<float>(group + name, out);
}

// Everything that calls HDF5, run in the child process: the datasets a model is built from,
// as the file holds them, and the expression names.
ArrayBundle read_datasets(const std::string& path) {
  const H5Reader h5(path);
  ArrayBundle out(std::filesystem::file_size(path));
  h5.read<int>("shape/representer/cells", out);
  read_basis_datasets(h5, "shape", out);
  if (h5.has("expression")) {
    read_basis_datasets(h5, "expression", out);
    out.add_text("expression/model/names", h5.string_attribute("expression/model", "names"));
  }
  if (h5.has("color")) h5.read<float>("color/model/mean", out);
  return out;
}

// The rest runs in the parent, on what the child read.

// `group`/model/{mean,pcaBasis,pcaVariance} for a model with n vertices.
LinearBasis read_basis(const ArrayBundle& arrays, const std::string& path, const std::string& group,
                       int n, Eigen::VectorXf* mean_out) {
  std::vector<uint64_t> dm, db, dv;
  auto mean = arrays.get<float>(group + "/model/mean", dm);
  auto basis = arrays.get<float>(group + "/model/pcaBasis", db);
  auto variance = arrays.get<float>(group + "/model/pcaVariance", dv);
  const uint64_t rows = 3 * static_cast<uint64_t>(n);
  if (mean.size() != rows) {
    throw std::runtime_error(path + ": '" + group + "/model/mean' is " + dims_text(dm) +
                             ", expected " + std::to_string(rows) + " values");
  }
  if (db.size() != 2 || db[0] != rows || db[1] != variance.size()) {
    throw std::runtime_error(path + ": '" + group + "/model/pcaBasis' is " + dims_text(db) +
                             ", expected " + std::to_string(rows) + "x" +
                             std::to_string(variance.size()));
  }
  LinearBasis out;
  out.basis = Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      basis.data(), db[0], db[1]);
  out.variance = Eigen::Map<Eigen::VectorXf>(variance.data(), variance.size());
  if (mean_out) *mean_out = Eigen::Map<Eigen::VectorXf>(mean.data(), mean.size());
  return out;
}

std::vector<std::string> expression_names(const std::string& text) {
  if (text.empty()) return {};
  try {
    return nlohmann::json::parse(text).get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception&) {
    return {};  // names are a convenience; a model without readable names still loads
  }
}

}  // namespace

FaceModel load_bfm2017(const std::string& path, const std::string& landmarks) {
  const ArrayBundle arrays =
      detail::read_in_child_process(path, "the HDF5 library", [&] { return read_datasets(path); });
  FaceModel model;
  model.name = "BFM2017 (" + path + ")";
  model.source = path;

  std::vector<uint64_t> dc;
  auto cells = arrays.get<int>("shape/representer/cells", dc);
  if (dc.size() != 2 || dc[0] != 3) {
    throw std::runtime_error(path + ": 'shape/representer/cells' is " + dims_text(dc) +
                             ", expected 3xM");
  }
  model.triangles =
      Eigen::Map<Eigen::Matrix<int, 3, Eigen::Dynamic, Eigen::RowMajor>>(cells.data(), 3, dc[1]);

  std::vector<uint64_t> dm;
  const auto mean_values = arrays.get<float>("shape/model/mean", dm);
  if (mean_values.empty() || mean_values.size() % 3 != 0) {
    throw std::runtime_error(path + ": 'shape/model/mean' has " +
                             std::to_string(mean_values.size()) + " values, not a multiple of 3");
  }
  const int n = static_cast<int>(mean_values.size() / 3);
  Eigen::VectorXf mean;
  model.identity = read_basis(arrays, path, "shape", n, &mean);
  model.mean = Eigen::Map<Eigen::Matrix3Xf>(mean.data(), 3, n);

  if (arrays.has("expression/model/pcaBasis")) {
    model.expression = read_basis(arrays, path, "expression", n, nullptr);
    model.expression->names = expression_names(arrays.text("expression/model/names"));
  }
  if (arrays.has("color/model/mean")) {
    std::vector<uint64_t> dcol;
    auto color = arrays.get<float>("color/model/mean", dcol);
    if (color.size() != mean_values.size()) {
      throw std::runtime_error(path + ": 'color/model/mean' is " + dims_text(dcol) + ", expected " +
                               std::to_string(mean_values.size()) + " values");
    }
    model.color = Eigen::Map<Eigen::Matrix3Xf>(color.data(), 3, n);
  }
  detail::finish_model(model, landmarks, false);
  return model;
}

}  // namespace shr
