#include <array>
#include <sstream>
#include <stdexcept>
#include <string>

#include "shr/common/limits.h"
#include "shr/registration/refinement.h"

namespace shr {

namespace {

// A number as a user types it (0.0001, 1e+09, nan), not std::to_string's 0.000100.
template <typename T>
std::string number(T value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// The comparison fails for NaN too.
template <typename T>
void check_range(const std::string& name, T value, T lo, T hi) {
  if (!(value >= lo && value <= hi))
    throw std::invalid_argument(name + " is " + number(value) + "; it must be " + number(lo) +
                                " to " + number(hi));
}

void check_sps(const std::vector<int>& sps) {
  if (sps.empty()) throw std::invalid_argument("sps: there must be at least one SP");
  std::array<bool, kNumFPs> named{};
  for (const int k : sps) {
    if (k < 0 || k >= kNumFPs)
      throw std::invalid_argument("sps: " + std::to_string(k) + " is not an FP (0 to " +
                                  std::to_string(kNumFPs - 1) + ")");
    if (named[static_cast<size_t>(k)])
      throw std::invalid_argument("sps: FP " + std::to_string(k) + " is named twice");
    named[static_cast<size_t>(k)] = true;
  }
}

}  // namespace

void validate(const RefinementParams& p) {
  check_range("iterations (T2)", p.iterations, 1, kMaxIterations);
  check_range("steps (T1)", p.steps, 1, kMaxSteps);
  check_range("step (epsilon2)", p.step_fraction, kMinStepFraction, kMaxStepFraction);
  check_range("blur", p.blur, 0.0f, kMaxScoreBlur);
  const float lambda[] = {p.weights.lambda1, p.weights.lambda2, p.weights.lambda3};
  for (int i = 0; i < 3; ++i)
    check_range("lambda" + std::to_string(i + 1) + " (weights)", lambda[i], 0.0f, kMaxScoreWeight);
  check_sps(p.sp_fps);
  check_range("peak sigma", p.peak.sigma, 0.05f, kMaxPeakSigma);
  // Within the caps above no product overflows: at most 19 · 1000 · 100 moves.
  const size_t moves =
      p.sp_fps.size() * static_cast<size_t>(p.steps) * static_cast<size_t>(p.iterations);
  if (moves > limits::kMaxTraceMoves)
    throw std::invalid_argument("sps x steps x iterations make " + std::to_string(moves) +
                                " moves; at most " + std::to_string(limits::kMaxTraceMoves) +
                                " are recorded");
}

}  // namespace shr
