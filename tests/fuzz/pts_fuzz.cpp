// libFuzzer target: the 300-W .pts reader, at the 68 points of a 300-W file.
#include "fuzz_input.h"
#include "shr/data/ibug_pts.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = shr::fuzz::write_file("input.pts", shr::fuzz::bytes(data, size));
  return shr::fuzz::run_reader([&] { shr::read_pts(path); });
}
