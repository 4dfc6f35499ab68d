// libFuzzer target: a policy file (format "shr-policy") and its weights beside it. The input
// is the JSON followed by the .npy (split at the .npy signature): p.json and p.npy.
#include "fuzz_input.h"
#include "shr/registration/policy_network.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto [json, npy] = shr::fuzz::split_at(shr::fuzz::bytes(data, size), "\x93NUMPY");
  const std::string path = shr::fuzz::write_file("p.json", json);
  shr::fuzz::write_file("p.npy", npy);
  return shr::fuzz::run_reader([&] { shr::load_policy_set(path); });
}
