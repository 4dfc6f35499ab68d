#include "shr/model/landmark_layout.h"

namespace shr {

const std::array<FpDefinition, kNumFPs>& fp_layout() {
  static const std::array<FpDefinition, kNumFPs> layout{{
      {"r_brow_outer", {18}},
      {"r_brow_centre", {20}},
      {"r_brow_inner", {22}},
      {"l_brow_inner", {23}},
      {"l_brow_centre", {25}},
      {"l_brow_outer", {27}},
      {"r_eye_outer", {37}},
      {"r_eye_centre", {38, 39, 41, 42}},
      {"r_eye_inner", {40}},
      {"l_eye_inner", {43}},
      {"l_eye_centre", {44, 45, 47, 48}},
      {"l_eye_outer", {46}},
      {"r_nostril", {32}},
      {"nose_tip", {31}},
      {"l_nostril", {36}},
      {"r_mouth_corner", {49}},
      {"mouth_centre", {63, 67}},
      {"l_mouth_corner", {55}},
      {"chin", {9}},
  }};
  return layout;
}

const std::array<NfpDefinition, kNumNFPs>& nfp_layout() {
  static const std::array<NfpDefinition, kNumNFPs> layout = [] {
    std::array<NfpDefinition, kNumNFPs> l{};
    static const char* const contour_names[17] = {
        "contour_01", "contour_02", "contour_03",      "contour_04", "contour_05", "contour_06",
        "contour_07", "contour_08", "contour_09_chin", "contour_10", "contour_11", "contour_12",
        "contour_13", "contour_14", "contour_15",      "contour_16", "contour_17"};
    for (int i = 0; i < 17; ++i) l[i] = {contour_names[i], i + 1, NfpKind::Contour};
    l[17] = {"nose_ridge_top", 28, NfpKind::NoseRidge};
    l[18] = {"nose_ridge_upper", 29, NfpKind::NoseRidge};
    l[19] = {"nose_ridge_lower", 30, NfpKind::NoseRidge};
    l[20] = {"nose_tip", 31, NfpKind::NoseRidge};
    return l;
  }();
  return layout;
}

Eigen::Matrix2Xf fps_from_ibug68(const Eigen::Matrix2Xf& ibug) {
  Eigen::Matrix2Xf fps(2, kNumFPs);
  for (int i = 0; i < kNumFPs; ++i) {
    Eigen::Vector2f sum = Eigen::Vector2f::Zero();
    for (int one_based : fp_layout()[i].ibug) sum += ibug.col(one_based - 1);
    fps.col(i) = sum / static_cast<float>(fp_layout()[i].ibug.size());
  }
  return fps;
}

Eigen::Matrix2Xf nfps_from_ibug68(const Eigen::Matrix2Xf& ibug) {
  Eigen::Matrix2Xf nfps(2, kNumNFPs);
  for (int i = 0; i < kNumNFPs; ++i) nfps.col(i) = ibug.col(nfp_layout()[i].ibug - 1);
  return nfps;
}

}  // namespace shr
