#include "shr/ui/compare.h"

#include "shr/evaluation/metrics.h"

namespace shr::ui {

namespace {

constexpr const char* kNames[kCompareWiths] = {"none", "previous", "fp-all", "fp-vis",
                                                "initial", "best", "policy"};

}  // namespace

const char* compare_name(CompareWith with) { return kNames[static_cast<int>(with)]; }

std::optional<CompareWith> compare_from_name(const std::string& name) {
  for (int i = 0; i < kCompareWiths; ++i)
    if (name == kNames[i]) return static_cast<CompareWith>(i);
  return std::nullopt;
}

std::optional<int> compared_move(const Registration& r, int shown, CompareWith with) {
  switch (with) {
    case CompareWith::PreviousMove:
      // Before move 0 stands the initial hypothesis; before that, nothing.
      if (shown < 0) return std::nullopt;
      return shown == 0 ? kMoveInitial : shown - 1;
    case CompareWith::FpAll:
      return kMoveFpAll;
    case CompareWith::FpVis:
      return kMoveFpVis;
    case CompareWith::Initial:
      return kMoveInitial;
    case CompareWith::Best:
      return r.trace.best_move;  // -1: the initial hypothesis was never beaten
    case CompareWith::None:
    case CompareWith::OtherPolicy:
      break;
  }
  return std::nullopt;
}

HypothesisErrors hypothesis_errors(const HypothesisOverlay& h, const Sample& sample,
                                   const Registration& r) {
  HypothesisErrors e;
  e.s = h.score.s;
  const auto& truth = sample.truth;
  if (!h.valid || !truth || sample.omega() <= 0) return e;
  e.nme = nme(h.projected.fps, truth->fps, sample.omega());
  if (truth->pose) e.nrme = nrme(*r.registered, h.pose, *truth, sample.omega());
  return e;
}

std::string comparison_label(const Comparison& c, int compared) {
  const std::string move =
      compared < 0 ? reference_name(compared) : "move " + std::to_string(compared + 1);
  if (c.with == CompareWith::OtherPolicy) return std::string(policy_kind_name(c.policy)) + ", " + move;
  return move;
}

}  // namespace shr::ui
