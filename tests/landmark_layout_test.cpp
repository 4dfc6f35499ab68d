#include "shr/model/landmark_layout.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace shr {
namespace {

TEST(LandmarkLayout, HasThePapersCounts) {
  EXPECT_EQ(fp_layout().size(), 19u);
  EXPECT_EQ(nfp_layout().size(), 21u);
}

TEST(LandmarkLayout, FpsFollowDesignOrderAndIbugIndices) {
  // DESIGN.md: 18 20 22 | 23 25 27 | 37 (38 39 41 42) 40 | 43 (44 45 47 48) 46 | 32 31 36 |
  // 49 (63 67) 55 | 9
  const std::vector<std::vector<int>> expected{{18},
                                               {20},
                                               {22},
                                               {23},
                                               {25},
                                               {27},
                                               {37},
                                               {38, 39, 41, 42},
                                               {40},
                                               {43},
                                               {44, 45, 47, 48},
                                               {46},
                                               {32},
                                               {31},
                                               {36},
                                               {49},
                                               {63, 67},
                                               {55},
                                               {9}};
  for (int i = 0; i < kNumFPs; ++i) EXPECT_EQ(fp_layout()[i].ibug, expected[i]) << "FP " << i;
}

TEST(LandmarkLayout, NfpsAreJawThenNoseRidge) {
  for (int i = 0; i < 17; ++i) {
    EXPECT_EQ(nfp_layout()[i].ibug, i + 1);
    EXPECT_EQ(nfp_layout()[i].kind, NfpKind::Contour);
  }
  for (int i = 17; i < kNumNFPs; ++i) {
    EXPECT_EQ(nfp_layout()[i].ibug, 28 + (i - 17));
    EXPECT_EQ(nfp_layout()[i].kind, NfpKind::NoseRidge);
  }
}

TEST(LandmarkLayout, ChinAndNoseTipAreSharedByFpsAndNfps) {
  EXPECT_EQ(fp_layout()[kChinFp].ibug, std::vector<int>{9});
  EXPECT_EQ(fp_layout()[kNoseTipFp].ibug, std::vector<int>{31});
  // 19 + 21 - 2 = 38 distinct points, as the paper's evaluation counts them.
  std::set<int> single;
  for (const auto& fp : fp_layout()) {
    if (fp.ibug.size() == 1) single.insert(fp.ibug[0]);
  }
  int shared = 0;
  for (const auto& nfp : nfp_layout()) shared += single.count(nfp.ibug);
  EXPECT_EQ(shared, 2);
}

TEST(LandmarkLayout, NamesAreUnique) {
  std::set<std::string> names;
  for (const auto& fp : fp_layout()) names.insert(std::string(fp.name));
  EXPECT_EQ(names.size(), 19u);
}

}  // namespace
}  // namespace shr
