// Comparing the hypothesis shown with another of the same sample, overlaid: the previous
// move (t against t-1), a reference hypothesis (FP(All), FP(Vis), the initial one, the best
// one), or the same move of the sample registered by another policy. What is compared is
// computed here; the renderer draws it in its own colour, with the residuals to the truth.
#pragma once

#include <optional>
#include <string>

#include "shr/ui/scene.h"

namespace shr::ui {

enum class CompareWith { None, PreviousMove, FpAll, FpVis, Initial, Best, OtherPolicy };
inline constexpr int kCompareWiths = 7;
const char* compare_name(CompareWith with);  // as --compare takes it: "previous", "fp-vis", ...
std::optional<CompareWith> compare_from_name(const std::string& name);

// What the hypothesis shown is compared with.
struct Comparison {
  CompareWith with = CompareWith::None;
  PolicyKind policy = PolicyKind::Greedy;  // OtherPolicy's
};

// The move of `r` that `with` compares move `shown` with (kMoveFpAll..n-1); nullopt for None
// and OtherPolicy (another registration), and for the previous move of the first hypothesis.
std::optional<int> compared_move(const Registration& r, int shown, CompareWith with);

// A hypothesis's figures for the panel: its score, its landmark error over ω where the truth
// has landmarks (NME of the 19 projected FPs) and NRME where it has a pose.
struct HypothesisErrors {
  float s = 0;
  std::optional<float> nme, nrme;
};
HypothesisErrors hypothesis_errors(const HypothesisOverlay& h, const Sample& sample,
                                   const Registration& r);

// The label of what is compared: "move 41", "FP(Vis)", "greedy, move 42".
std::string comparison_label(const Comparison& c, int compared);

}  // namespace shr::ui
