// libFuzzer target: the .npy reader (confidence maps, policy weights).
#include "fuzz_input.h"
#include "shr/data/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = shr::fuzz::write_file("input.npy", shr::fuzz::bytes(data, size));
  return shr::fuzz::run_reader([&] { shr::read_npy(path); });
}
