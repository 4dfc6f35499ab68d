// libFuzzer target: the CVAT for images 1.1 XML reader (expat, with entity declarations refused).
#include "fuzz_input.h"
#include "shr/data/cvat_xml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(shr::fuzz::bytes(data, size));
  return shr::fuzz::run_reader([&] { shr::parse_cvat_xml(text, "input.xml"); });
}
