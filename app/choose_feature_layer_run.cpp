// shr build-reference --choose-layer's run, in the torch plugin (learning.h).
#include <cstdio>

#include "dataset_loading.h"
#include "learning_runs.h"
#include "shr/learn/feature_layer.h"
#include "shr/model/face_model_io.h"

namespace shr::app {

void run_choose_feature_layer(const std::vector<std::string>& entries, const std::string& fp_net) {
  std::vector<Sample> faces;
  BatchErrors errors;
  for (Sample& s : read_all(entries, "read", [](const std::string& e) { return read_dataset_entry(e); }, errors))
    if (s.truth) faces.push_back(std::move(s));
  errors.check(entries.size(), "entries");  // a layer chosen without them would not be the paper's
  const FaceModel face = load_face_model("default");
  const std::vector<int> classes = pose_classes(faces, RegistrationModel(face, face.mean));
  const FeatureLayerChoice c = choose_feature_layer(fp_net, faces, classes);
  static const char* const names[] = {"encoder 20x20", "bottleneck 10x10", "decoder 20x20", "decoder 40x40"};
  std::printf("LDA over %d faces in %d of %d pose classes (J = tr S_b / tr S_w):\n", c.faces,
              c.classes, kPoseClasses);
  for (size_t l = 0; l < c.criterion.size(); ++l)
    std::printf("  layer %zu (%s): J = %.4f%s\n", l, names[l], c.criterion[l], static_cast<int>(l) == c.chosen ? "  <- chosen" : "");
  std::printf("set %s's feature layer to %d\n", fp_net.c_str(), c.chosen);
}

}  // namespace shr::app
