// libFuzzer target: a network's description (format "shr-detector"); the network it names is
// not loaded.
#include "fuzz_input.h"
#include "shr/detection/torchscript_detector.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = shr::fuzz::write_file("fp_net.json", shr::fuzz::bytes(data, size));
  return shr::fuzz::run_reader([&] { shr::load_detector_description(path); });
}
