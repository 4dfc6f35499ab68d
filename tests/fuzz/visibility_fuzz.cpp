// libFuzzer target: the visibility model reader (format "shr-visibility").
#include "fuzz_input.h"
#include "shr/registration/visibility.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = shr::fuzz::write_file("v.json", shr::fuzz::bytes(data, size));
  return shr::fuzz::run_reader([&] { shr::load_visibility_model(path); });
}
