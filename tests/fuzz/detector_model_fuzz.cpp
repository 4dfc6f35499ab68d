// libFuzzer target: the detector model's parameters (`shr synth --detector FILE`), from text.
#include "fuzz_input.h"
#include "shr/synthetic/detector_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(shr::fuzz::bytes(data, size));
  shr::DetectorModel model;
  return shr::fuzz::run_reader([&] { shr::apply_detector_json(model, text, "detector.json"); });
}
