// The layer table: each row's toggle, key, session key and flag reach exactly its layer.
#include "shr/ui/layers.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>

#include "shr/ui/session.h"
#include "shr/ui/window.h"

namespace shr {
namespace {

TEST(LayerTable, EachToggleFlipsExactlyItsRowsLayer) {
  for (const ui::LayerRow& row : ui::layer_table()) {
    ui::ViewState v;
    const ui::Layers before = v.layers;
    apply(row.toggle, v, ui::Scene{});
    for (const ui::LayerRow& other : ui::layer_table()) {
      EXPECT_EQ(v.layers.*other.shown, (&other == &row) != (before.*other.shown))
          << "toggling " << row.session_key << ", " << other.session_key;
    }
    apply(row.toggle, v, ui::Scene{});
    EXPECT_EQ(v.layers.*row.shown, before.*row.shown) << row.session_key;
  }
}

TEST(LayerTable, EachKeyReachesItsToggleAsTheWindowLooksItUp) {
  std::set<std::pair<int, bool>> keys;
  for (const ui::LayerRow& row : ui::layer_table()) keys.insert({row.key, row.shift});
  for (const ui::LayerRow& row : ui::layer_table()) {
    EXPECT_EQ(ui::command_for_key(row.key, row.shift), row.toggle) << row.session_key;
    // Without a shifted row of its own, the key takes Shift too (Shift+I is I).
    if (!row.shift && !keys.count({row.key, true})) {
      EXPECT_EQ(ui::command_for_key(row.key, true), row.toggle) << row.session_key;
    }
  }
}

TEST(LayerTable, NoTwoRowsShareAKeySessionKeyFlagOrCommand) {
  std::set<std::pair<int, bool>> keys;
  std::set<std::string> session_keys, flags;
  std::set<ui::Command> commands;
  for (const ui::LayerRow& row : ui::layer_table()) {
    EXPECT_TRUE(keys.insert({row.key, row.shift}).second) << row.session_key;
    EXPECT_TRUE(session_keys.insert(row.session_key).second) << row.session_key;
    EXPECT_TRUE(commands.insert(row.toggle).second) << row.session_key;
    if (row.flag) {
      EXPECT_TRUE(flags.insert(row.flag).second) << row.flag;
    }
    EXPECT_EQ(ui::layer_row(row.toggle), &row);
  }
}

TEST(LayerTable, TheHelpListsEachLayerItNames) {
  for (const ui::LayerRow& row : ui::layer_table()) {
    if (row.help_line == 0) continue;
    bool listed = false;
    for (const ui::KeyHelp& k : ui::key_help())
      listed |= k.what.find(row.help) != std::string::npos &&
                k.what.find(" on / off") != std::string::npos;
    EXPECT_TRUE(listed) << row.help;
  }
}

TEST(LayerTable, EveryLayerRoundTripsThroughASession) {
  for (const ui::LayerRow& row : ui::layer_table()) {
    ui::Session s;
    s.view.layers.*row.shown = !(s.view.layers.*row.shown);
    const ui::Layers back = ui::parse_session(ui::session_json(s), "test").view.layers;
    for (const ui::LayerRow& other : ui::layer_table())
      EXPECT_EQ(back.*other.shown, s.view.layers.*other.shown)
          << row.session_key << ", " << other.session_key;
  }
}

}  // namespace
}  // namespace shr
