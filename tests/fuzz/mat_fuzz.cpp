// libFuzzer target: a BFM2009 MATLAB model (matio), with a sidecar of the 68 iBUG points on its first
// vertices (written once).
#include "../test_support.h"
#include "fuzz_input.h"
#include "shr/model/face_model_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string sidecar =
      shr::fuzz::write_file("landmarks.json", shr::test::sidecar_json());
  const std::string path = shr::fuzz::write_file("01_MorphableModel.mat", shr::fuzz::bytes(data, size));
  return shr::fuzz::run_reader([&] { shr::load_bfm2009(path, sidecar); });
}
