// libFuzzer target: a dataset entry's sample JSON and the image it names. The input is the
// JSON followed by a PNG (split at the PNG signature), written as the seeds' names:
// 000007.json and 000007.png.
#include "fuzz_input.h"
#include "shr/data/sample_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto [json, png] = shr::fuzz::split_at(shr::fuzz::bytes(data, size), "\x89PNG");
  const std::string path = shr::fuzz::write_file("000007.json", json);
  shr::fuzz::write_file("000007.png", png);
  return shr::fuzz::run_reader([&] { shr::read_sample(path); });
}
