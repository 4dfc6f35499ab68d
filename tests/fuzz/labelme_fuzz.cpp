// libFuzzer target: the labelme JSON reader.
#include "fuzz_input.h"
#include "shr/data/labelme_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(shr::fuzz::bytes(data, size));
  return shr::fuzz::run_reader([&] { shr::parse_labelme_json(text, "input.json"); });
}
