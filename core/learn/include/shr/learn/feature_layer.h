// The paper's choice of FP-net's layer for shape retrieval (Section 3.3): the intermediate
// layer whose features best separate head poses, by linear discriminant analysis over 45 pose
// classes (5 yaw x 3 pitch x 3 roll). Poses come from a weak-perspective fit of the face
// model's FPs to the ground-truth FPs.
//
// Choices the paper leaves open, made here:
// - the LDA criterion is Fisher's trace ratio J = tr(S_b) / tr(S_w) (between-class over
//   within-class scatter): the candidates have 512 to 2,048 dimensions for ~1,000 faces, so
//   S_w is singular and tr(S_w^-1 S_b) is not defined; the ratio is, and is invariant to each
//   layer's scale;
// - yaw bins at ±15° and ±45°, pitch and roll at ±10° (300-W's pitch and roll are small).
// In shr_learn: it runs the network.
#pragma once

#include <string>
#include <vector>

#include "shr/data/sample.h"
#include "shr/registration/hypothesis.h"

namespace shr {

inline constexpr int kPoseClasses = 45;

// The pose class (0..44) of yaw, pitch and roll in degrees.
int pose_class(float yaw, float pitch, float roll);

// The pose class of each face: `model`'s FPs fitted to its true FPs. Faces whose fit fails
// get -1 (left out of the criterion).
std::vector<int> pose_classes(const std::vector<Sample>& faces, const RegistrationModel& model);

// Fisher's trace ratio of features (one row per face) over their classes (-1: left out).
// Throws std::invalid_argument when fewer than two classes hold faces.
double fisher_criterion(const std::vector<std::vector<float>>& features, const std::vector<int>& classes);

struct FeatureLayerChoice {
  std::vector<double> criterion;  // J per candidate layer (detector_network.h's order)
  int chosen = 0;
  int faces = 0, classes = 0;     // faces with a class, classes with a face
};

// Runs the FP-net of `description` (made by shr train-detector: it has the candidate layers)
// on each face's view, scores every candidate and sets the module's feature layer to the best
// one, saving the module in place. Throws std::runtime_error naming the file when the network
// is not one of shr train-detector's.
FeatureLayerChoice choose_feature_layer(const std::string& description,
                                        const std::vector<Sample>& faces,
                                        const std::vector<int>& classes);

}  // namespace shr
