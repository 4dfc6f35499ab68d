// The known answer for speed work on the refinement: traces of a fixed set of synthetic
// samples (default face, three occlusion levels, the shipped policy networks and greedy),
// recorded before the inner loop was optimised, in tests/data/reference_traces.csv. Every
// move must match: iteration, SP, step and action exactly, the bits of τ exactly (a hash),
// and the SP position, pose and scores within 1e-6 (relative above 1), the probabilities
// within 5e-5: a build for another instruction set (SHR_NATIVE, AVX-512) sums the policy's
// matrix-vector products in another order, which moved one probability by 1.2e-5 and nothing
// else beyond 1e-6.
//
// Regenerate (only when a change is meant to alter registrations, and say so):
//   SHR_UPDATE_GOLDEN=1 build/tests/shr_core_tests --gtest_filter='TraceEquality.*'
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "shr/registration/registration_setup.h"
#include "shr/synthetic/synthetic_world.h"
#include "test_support.h"

namespace shr {
namespace {

constexpr double kTolerance = 1e-6, kProbabilityTolerance = 5e-5;

std::string reference_path() {
  return std::string(SHR_TEST_GOLDEN_DIR) + "/../data/reference_traces.csv";
}

// FNV-1a over τ's descriptor bits (the z-scores follow from the pose, compared apart).
std::string bits_hash(const Eigen::VectorXf& state) {
  uint64_t h = 1469598103934665603ull;
  for (int i = 0; i < state.size() - 2 * kNumFPs; ++i) {
    h ^= state[i] > 0.5f ? 1u : 0u;
    h *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

void put(std::ostringstream& out, double v) {
  char text[32];
  std::snprintf(text, sizeof text, ",%.8g", v);
  out << text;
}

// One CSV line per move: the exact fields first (iteration, SP, step, action, τ's bits),
// then the numbers compared within the tolerance.
std::string move_line(const Move& m) {
  std::ostringstream out;
  out << m.iteration << ',' << m.sp << ',' << m.step << ',' << action_name(m.action) << ','
      << bits_hash(m.state);
  for (float p : m.probabilities) put(out, p);
  put(out, m.sp_positions(0, m.sp)), put(out, m.sp_positions(1, m.sp));
  put(out, m.pose.scale);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) put(out, m.pose.rotation(r, c));
  put(out, m.pose.translation.x()), put(out, m.pose.translation.y());
  put(out, m.score.s1), put(out, m.score.s2), put(out, m.score.s3), put(out, m.score.s);
  return out.str();
}

std::string run_line(const Trace& t) {
  std::ostringstream out;
  out << "run," << t.sample_id << ',' << t.policy << ',' << t.moves.size() << ',' << t.best_move;
  put(out, t.initial.score.s), put(out, t.best.score.s);
  return out.str();
}

// The fixed set: one sample at each of three occlusion levels, each registered by the
// networks and by greedy, T2 = 2 iterations of T1 = 15 steps (the file stays small).
std::vector<std::string> current_lines() {
  const std::optional<FaceModel> model = test::default_model();
  const RegistrationSetup setup({}, {PolicyKind::Network, PolicyKind::Greedy});
  RefinementParams p;
  p.iterations = 2;
  p.steps = 15;
  std::vector<std::string> lines;
  const float levels[] = {0.0f, 0.16f, 0.4f};
  for (int i = 0; i < 3; ++i) {
    SynthConfig c;
    c.occlusion_levels = {levels[i]};
    const Sample s = synthesize(*model, "default", c, 17, i);
    const RegistrationModel m = setup.model_for(s);
    for (PolicyKind kind : {PolicyKind::Network, PolicyKind::Greedy}) {
      const Trace t = refine(setup.input_for(s, m), *setup.make_policy(kind, &s), p);
      lines.push_back(run_line(t));
      for (const Move& mv : t.moves) lines.push_back(move_line(mv));
    }
  }
  return lines;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  return fields;
}

// Both kinds of line start with five exact fields (a run's: "run", sample, policy, moves,
// best move); the numbers after them are compared within the tolerance.
constexpr size_t kExactFields = 5;
// A move's line then has its four action probabilities.
constexpr size_t kProbabilityFields = 4;

void expect_same_line(const std::string& want, const std::string& have, size_t row) {
  const std::vector<std::string> w = split(want), h = split(have);
  ASSERT_EQ(w.size(), h.size()) << "row " << row << ": " << want << " vs " << have;
  for (size_t k = 0; k < w.size(); ++k) {
    if (k < kExactFields) {
      ASSERT_EQ(w[k], h[k]) << "row " << row << " field " << k << ": " << want << " vs " << have;
    } else {
      const double a = std::stod(w[k]), b = std::stod(h[k]);
      const bool probability = w[0] != "run" && k < kExactFields + kProbabilityFields;
      EXPECT_LE(std::abs(a - b), (probability ? kProbabilityTolerance : kTolerance) * std::max(1.0, std::abs(a)))
          << "row " << row << " field " << k << ": " << want << " vs " << have;
    }
  }
}

TEST(TraceEquality, EveryMoveMatchesTheReferenceTraces) {
  if (!test::default_model()) GTEST_SKIP() << "the default model (npm package) is not available here";
  const std::vector<std::string> lines = current_lines();
  if (const char* update = std::getenv("SHR_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    std::ofstream out(reference_path());
    out << "# shr reference traces: see tests/trace_equality_test.cpp (SHR_UPDATE_GOLDEN=1 rewrites)\n";
    for (const std::string& l : lines) out << l << '\n';
    GTEST_SKIP() << "rewrote " << reference_path();
  }
  std::ifstream in(reference_path());
  ASSERT_TRUE(in) << reference_path() << " is missing (SHR_UPDATE_GOLDEN=1 writes it)";
  std::vector<std::string> reference;
  for (std::string l; std::getline(in, l);)
    if (!l.empty() && l[0] != '#') reference.push_back(l);
  ASSERT_EQ(reference.size(), lines.size());
  for (size_t r = 0; r < lines.size(); ++r) expect_same_line(reference[r], lines[r], r);
}

}  // namespace
}  // namespace shr
