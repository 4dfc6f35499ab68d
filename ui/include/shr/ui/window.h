// The interactive viewer: a GLFW window (OpenGL 3.3 core) drawing the same Studio frame as
// the headless path, with keyboard and mouse control.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "shr/ui/commands.h"
#include "shr/ui/sample_source.h"
#include "shr/ui/view_state.h"

namespace shr::ui {

// Saves the session of a view (Ctrl+S); returns what to tell the user.
using SaveSession = std::function<std::string(const ViewState&)>;

// The command of a key of the window (a GLFW_KEY_*, with or without Shift), when it has one:
// the layer table's keys, then the others (commands.h); Esc, which closes, and Ctrl+S have none.
std::optional<Command> command_for_key(int key, bool shift);
// The command of a key with Ctrl (Ctrl+S saves the session, outside the commands): Ctrl+Z
// undoes a correction, Ctrl+Y and Ctrl+Shift+Z redo it.
std::optional<Command> command_for_ctrl_key(int key, bool shift);

// Runs until the window is closed or Esc is pressed. Throws std::runtime_error when no
// window can be opened (no display, no OpenGL 3.3).
void run_window(SampleSource& source, const ViewState& view, int width, int height,
                const SaveSession& save = {});

}  // namespace shr::ui
