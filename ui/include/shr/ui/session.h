// A saved viewer session: where the samples come from (for the synthetic world, the generator
// settings its panel edits) and everything the view shows (sample, move, policy, layers, the
// inspected landmark, opacities, camera, panels; not a what-if), as JSON, format
// "shr-session" version 1 (a file without generator settings has the viewer's default ones).
// The window saves one with Ctrl+S; `shr-studio --session FILE` restores it, in the window or
// headlessly with --render-to, and renders exactly what was on screen.
#pragma once

#include <cstdint>
#include <string>

#include "shr/ui/sample_source.h"
#include "shr/ui/view_state.h"

namespace shr::ui {

struct Session {
  std::string dataset;         // empty: the synthetic world
  std::string model = "default";  // the synthetic world's face model, or a dataset's (--model)
  std::string landmarks;          // its sidecar, when not the default one
  uint64_t seed = kDefaultSampleSeed;  // the synthetic world's seed
  // Its settings; saved are those the generator panel edits (fixed pose, occlusion level).
  SynthConfig generator = default_generator_config();
  std::string references;         // a reference database for SP retrieval; empty: none
  ViewState view;                 // its messages, requests and playback are not saved
};

std::string session_json(const Session& session);
// Throws std::runtime_error naming `what` (the file) and the field that is wrong.
Session parse_session(const std::string& text, const std::string& what);

void save_session(const std::string& path, const Session& session);
Session load_session(const std::string& path);

}  // namespace shr::ui
