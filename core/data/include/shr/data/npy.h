// NumPy .npy files (format versions 1.0 to 3.0), so that researchers can write confidence
// maps with numpy.save and read ours with numpy.load.
#pragma once

#include <string>
#include <vector>

namespace shr {

struct NpyArray {
  std::vector<size_t> shape;
  std::vector<float> data;  // C order
};

// Writes little-endian float32, C order, format version 1.0.
void write_npy(const std::string& path, const NpyArray& array);

// Reads float32 or float64 (converted), either byte order, C order. Throws std::runtime_error
// naming the file and what is wrong (not .npy, Fortran order, other dtypes, truncated data).
NpyArray read_npy(const std::string& path);

}  // namespace shr
