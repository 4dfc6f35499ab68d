// libFuzzer target: the trace JSON reader (ID.trace.json).
#include "fuzz_input.h"
#include "shr/registration/trace_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = shr::fuzz::write_file("input.trace.json", shr::fuzz::bytes(data, size));
  return shr::fuzz::run_reader([&] { shr::read_trace(path); });
}
