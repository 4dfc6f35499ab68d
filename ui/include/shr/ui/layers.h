// The layer table: each boolean of Layers once, with every name it goes by. The session,
// the toggle commands, the window's keys, the panel's checkboxes, the help overlay and
// shr-studio's flags all read it, so a new layer is its field, its row, its Command and its
// drawing code.
#pragma once

#include <vector>

#include "shr/ui/commands.h"
#include "shr/ui/view_state.h"

namespace shr::ui {

struct LayerRow {
  const char* session_key;  // in the session's "layers" (the names old sessions use)
  bool Layers::*shown;
  Command toggle;
  int key;     // the window's key for the toggle (GLFW_KEY_*)
  bool shift;  // with Shift (a row without takes its key with Shift too, unless one with does)
  // The panel's checkbox, at `panel_x` on the line of the previous one (0: on a new line),
  // with the opacity slider `opacity` beside it; no label: the panel has no checkbox for it
  // among the layers.
  const char* label;
  float panel_x;
  float Layers::*opacity;
  // Rows with the same help line share one line of the help overlay ("I  M  L  on / off"),
  // each named by `help`; line 0: the help lists it with other keys.
  int help_line;
  const char* help;
  const char* flag;  // shr-studio's flag that turns it on, with its help; null: none
  const char* flag_help;
};

const std::vector<LayerRow>& layer_table();
// The row `command` toggles; null when it toggles no layer.
const LayerRow* layer_row(Command command);

}  // namespace shr::ui
