#include "shr/ui/layers.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace shr::ui {

const std::vector<LayerRow>& layer_table() {
  using C = Command;
  using L = Layers;
  // In the panel's order, but for the SPs, which the help lists before the occluders.
  static const std::vector<LayerRow> rows{
      {"panels", &L::panels, C::TogglePanels, GLFW_KEY_TAB, false, nullptr, 0, nullptr, 0,
       nullptr, nullptr, nullptr},  // --no-panels hides them (shr_studio_main.cpp)
      {"help", &L::help, C::ToggleHelp, GLFW_KEY_F1, false, nullptr, 0, nullptr, 0, nullptr,
       nullptr, nullptr},
      {"image", &L::image, C::ToggleImage, GLFW_KEY_I, false, "image", 0, &L::image_opacity, 1,
       "image", nullptr, nullptr},
      {"mesh", &L::mesh, C::ToggleMesh, GLFW_KEY_M, false, "mesh", 0, &L::mesh_opacity, 1, "mesh",
       nullptr, nullptr},
      {"shaded", &L::shaded, C::ToggleShaded, GLFW_KEY_M, true, "shaded", 0, &L::shaded_opacity,
       2, "the hypothesis's mesh shaded", "--shaded",
       "Show the hypothesis's registered mesh shaded under the wireframe (Shift+M)"},
      {"true_mesh", &L::true_mesh, C::ToggleTrueMesh, GLFW_KEY_W, false, "true mesh (W)", 0,
       nullptr, 4, "the true mesh", "--true-mesh",
       "Show the true mesh: the sample's own model at its true pose, where it has one (W)"},
      {"face_box", &L::face_box, C::ToggleFaceBox, GLFW_KEY_C, false, "face box (C)", 170,
       nullptr, 4, "the face box", "--face-box",
       "Show the face's landmark box: the face detector's, or the one given (C)"},
      {"landmarks", &L::landmarks, C::ToggleLandmarks, GLFW_KEY_L, false, "landmarks", 0,
       nullptr, 1, "landmarks", nullptr, nullptr},
      {"sps", &L::sps, C::ToggleSensiblePoints, GLFW_KEY_S, false, "SPs", 230, nullptr, 1, "SPs",
       nullptr, nullptr},
      {"occluders", &L::occluders, C::ToggleOccluders, GLFW_KEY_O, false, "occluders", 120,
       nullptr, 1, "occluders", nullptr, nullptr},
      {"descriptors", &L::descriptors, C::ToggleDescriptors, GLFW_KEY_D, false, "tau samples (D)",
       0, nullptr, 3, "tau's samples", "--descriptors",
       "Show the state descriptor's samples: each FP's 20-sample pattern in its 14x14 "
       "neighbourhood, each NFP's 6 samples across its sampling line (D in the window)"},
      {"sampling_lines", &L::sampling_lines, C::ToggleSamplingLines, GLFW_KEY_T, false,
       "sampling lines (T)", 170, nullptr, 3, "sampling lines", "--sampling-lines",
       "Show the sampling lines Theta1 and Theta2 with the score's samples along them (T)"},
      {"retrieval", &L::retrieval, C::ToggleRetrieval, GLFW_KEY_G, false, "retrieved shapes (G)",
       0, nullptr, 3, "retrieved shapes", "--retrieval",
       "Show the retrieved reference shapes and their median, when the SPs were initialised by "
       "retrieval (G; needs --references)"},
      {"residuals", &L::residuals, C::ToggleResiduals, GLFW_KEY_E, false, "residuals (E)", 0,
       nullptr, 4, "residuals to the truth", "--residuals",
       "Show arrows from the hypothesis's FPs (and the compared hypothesis's) to the true FPs (E)"},
      {"detections", &L::detections, C::ToggleDetections, GLFW_KEY_X, false, "FP-net x_a (X)",
       170, nullptr, 3, "FP-net's detections", "--detections",
       "Show FP-net's detected FPs x_a by their visibility decisions: + judged visible, x judged "
       "occluded; green where the truth agrees, red where it does not (X)"},
      // The panel shows its checkbox with the map layer, the help beside the map layer's key.
      {"map_blurred", &L::map_blurred, C::ToggleBlurredMaps, GLFW_KEY_K, false, nullptr, 0,
       nullptr, 0, nullptr, "--blurred",
       "Show the maps blurred as the alignment score and the state sample them (K)"},
  };
  return rows;
}

const LayerRow* layer_row(Command command) {
  for (const LayerRow& row : layer_table())
    if (row.toggle == command) return &row;
  return nullptr;
}

}  // namespace shr::ui
