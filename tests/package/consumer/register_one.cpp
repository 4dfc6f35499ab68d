// A synthetic face of the default model, registered with the greedy policy: what a program of
// another project does with shr::core. Prints the version, the moves and the scores.
#include <cmath>
#include <cstdio>
#include <exception>

#include "shr/common/version.h"
#include "shr/model/face_model_io.h"
#include "shr/registration/registration_setup.h"
#include "shr/synthetic/synthetic_world.h"

int main() try {
  const shr::FaceModel model = shr::load_face_model("default");
  const shr::Sample sample = shr::synthesize(model, "default", shr::SynthConfig{}, /*seed=*/4, /*index=*/0);
  const shr::RegistrationSetup setup({}, {shr::PolicyKind::Greedy});
  const shr::Trace trace =
      setup.register_sample(sample, setup.model_for(sample, model), shr::PolicyKind::Greedy);
  std::printf("%s: %zu moves, s %.3f (initial %.3f)\n", shr::shr_version_string().c_str(),
              trace.moves.size(), trace.best.score.s, trace.initial.score.s);
  return std::isfinite(trace.best.score.s) && trace.best.score.s >= trace.initial.score.s ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "register_one: %s\n", e.what());
  return 1;
}
