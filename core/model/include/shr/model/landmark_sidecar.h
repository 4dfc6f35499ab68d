// The landmark sidecar: a JSON file that maps the 68 iBUG points onto a model's vertices.
// Its layout is the one ICT-FaceKit publishes (and ../shared/models uses):
//   { "ibug68": [68 vertex ids, 0-based],
//     "jaw_right_extended": [...], "jaw_left_extended": [...],   (optional)
//     "units": "mm" | "cm" | "m" }                                (optional, mesh files only)
// The jaw lists are the mandible line from ear to chin on the subject's right and left;
// they extend the contour candidate lines towards the back of the head (landmark_table.cpp).
#pragma once

#include <string>
#include <vector>

namespace shr {

struct LandmarkSidecar {
  std::vector<int> ibug68;
  std::vector<int> jaw_right;
  std::vector<int> jaw_left;
  float units_to_mm = 1.0f;
};

// Throws std::runtime_error naming the file and the field on any problem.
LandmarkSidecar read_landmark_sidecar(const std::string& path);

// The sidecar a model file uses when none is named: "<stem>.landmarks.json" beside it, else
// "landmarks.json" in the same folder. Returns an empty string when neither exists.
std::string find_landmark_sidecar(const std::string& model_path);

}  // namespace shr
