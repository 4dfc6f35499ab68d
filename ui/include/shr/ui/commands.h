// Time control and display toggles as one set of commands, used alike by the keyboard, the
// panel's buttons and the command line, so that all three mean the same thing and the
// semantics can be tested without rendering.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "shr/ui/scene.h"
#include "shr/ui/view_state.h"

namespace shr::ui {

enum class Command {
  NextMove,           // one move on (past the last: stays)
  PreviousMove,       // one move back (before the first: the initial hypothesis)
  NextRun,            // to the first move of the next SP's run
  PreviousRun,        // to the first move of this run, or of the previous one when there
  NextIteration,      // to the first move of the next iteration
  PreviousIteration,  // likewise back
  InitialHypothesis,
  BestHypothesis,
  FpAllHypothesis,  // the baselines (moves kMoveFpAll, kMoveFpVis); a step goes on from the
  FpVisHypothesis,  // initial hypothesis
  NextSample,
  PreviousSample,
  TogglePanels,
  ToggleImage,
  ToggleMesh,      // the hypothesis's registered mesh (wireframe)
  ToggleShaded,    // the hypothesis's mesh shaded
  ToggleTrueMesh,  // the true mesh (the sample's own model at the true pose)
  ToggleFaceBox,   // the face's landmark box
  ToggleLandmarks,
  ToggleSensiblePoints,
  ToggleOccluders,
  ToggleDescriptors,    // τ's samples
  ToggleSamplingLines,  // Θ1, Θ2 and s3's samples
  ToggleRetrieval,      // the retrieved reference shapes and their median
  ToggleResiduals,      // arrows from the hypotheses' FPs to the truth's
  ToggleDetections,     // FP-net's detected FPs, by their visibility decisions
  ClearWhatIf,          // back to the trace's hypothesis (any move or sample change does too)
  ToggleReview,         // the dataset table
  NextFailure,          // the next / previous sample failing by the review's metric and
  PreviousFailure,      // threshold (by index)
  ToggleFlag,           // flag the sample, or unflag it
  ToggleOccluded,       // the picked true landmark's occluded flag (correction_editor.h);
  UndoCorrection,       // the corrections' commands are left in view.requests.correction
  RedoCorrection,
  NextMapLayer,
  ToggleBlurredMaps,  // the maps as detected, or as the score samples them (blurred)
  NextPolicy,  // network → greedy → random → network: the sample is registered again
  ResetView,
  ToggleHelp,
  TogglePlay,  // play from the shown move (from the start when at the last), or pause
};

// Playback: turns `seconds` of play into moves at view.playback.speed; stops at the last move.
void advance_playback(ViewState& view, const Scene& scene, double seconds);

// The keys of the window and what they do, for the help overlay and the panel (the window's
// key handler maps the same keys; window.cpp). The layers' lines come from the layer table.
struct KeyHelp {
  std::string keys;
  std::string what;
};
const std::vector<KeyHelp>& key_help();

// Applies a command to the view. Moves are bounded by the scene's registration (none: move
// commands do nothing); sample bounds are the source's (Studio clamps them). The review's
// commands (failures, flags) are left in view.requests.review for the review's owner.
void apply(Command command, ViewState& view, const Scene& scene);

}  // namespace shr::ui
