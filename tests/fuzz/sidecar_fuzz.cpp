// libFuzzer target: the landmark sidecar reader (MODEL.landmarks.json).
#include "fuzz_input.h"
#include "shr/model/landmark_sidecar.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = shr::fuzz::write_file("face.landmarks.json", shr::fuzz::bytes(data, size));
  return shr::fuzz::run_reader([&] { shr::read_landmark_sidecar(path); });
}
