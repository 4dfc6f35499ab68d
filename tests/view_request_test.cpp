#include "shr/ui/view_request.h"

#include <gtest/gtest.h>

#include "shr/ui/headless.h"
#include "ui_test_support.h"

namespace shr {
namespace {

class ViewRequest : public test::DefaultScene {
 protected:
  std::string asking(const ui::ViewState& v, int samples = 20) const {
    return ui::out_of_range_request(v, samples, scene_);
  }
};

TEST_F(ViewRequest, ASampleBeyondTheLastNamesTheFlagTheValueAndTheRange) {
  ui::ViewState v;
  v.nav.sample_index = 25;
  EXPECT_EQ(asking(v), "--sample 25 is out of range: there are 20 samples, 0 to 19");
  v.nav.sample_index = 19;
  EXPECT_EQ(asking(v), "");
  v.nav.sample_index = -1;
  EXPECT_EQ(asking(v), "--sample -1 is out of range: there are 20 samples, 0 to 19");
}

TEST_F(ViewRequest, AMovePastTheProtocolsIsRefusedButBestAndTheBaselinesAreNot) {
  // The paper's protocol: N = 3 SPs, T1 = 30 steps, T2 = 4 iterations: 360 moves.
  ui::ViewState v;
  v.nav.move = 998;  // --move 999
  EXPECT_EQ(asking(v),
            "--move 999 is out of range: this registration has moves 1 to 360 (or initial, best, "
            "fp-all, fp-vis)");
  v.nav.move = 359;
  EXPECT_EQ(asking(v), "");
  v.nav.move = 360;
  EXPECT_NE(asking(v), "");
  for (int move : {ui::kMoveBest, ui::kMoveFpAll, ui::kMoveFpVis, ui::kMoveInitial}) {
    v.nav.move = move;
    EXPECT_EQ(asking(v), "") << move;
  }
}

TEST_F(ViewRequest, AMapIndexCountsTheMapsOfTheLayerShown) {
  ui::ViewState v;
  v.layers.map_index = 19;
  EXPECT_EQ(asking(v), "");  // no single map shown
  v.layers.map = ui::MapLayer::Fp;
  EXPECT_EQ(asking(v), "--map-index 19 is out of range: H_a has 19 maps, 0 to 18");
  v.layers.map = ui::MapLayer::Nfp;
  EXPECT_EQ(asking(v), "");  // H_b: 21 maps
  v.layers.map_index = 21;
  EXPECT_EQ(asking(v), "--map-index 21 is out of range: H_b has 21 maps, 0 to 20");
}

TEST_F(ViewRequest, HeadlessReportsItAndThePanelShowsIt) {
  ui::ViewState v;
  v.nav.move = 998;
  const ui::HeadlessFrame frame = ui::render_headless(*source_, v, 320, 200);
  EXPECT_EQ(frame.request_error.rfind("--move 999 is out of range", 0), 0u) << frame.request_error;
  EXPECT_EQ(frame.error, frame.request_error);  // the panel's error line
  v.nav.move = ui::kMoveBest;
  EXPECT_EQ(ui::render_headless(*source_, v, 320, 200).request_error, "");
}

}  // namespace
}  // namespace shr
