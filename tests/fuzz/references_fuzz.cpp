// libFuzzer target: the reference database reader (format "shr-references").
#include "fuzz_input.h"
#include "shr/registration/sensible_points.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = shr::fuzz::write_file("refs.json", shr::fuzz::bytes(data, size));
  return shr::fuzz::run_reader([&] { shr::load_reference_database(path); });
}
