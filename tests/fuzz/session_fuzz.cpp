// libFuzzer target: the viewer's session reader, from text (it needs no GL context).
#include "fuzz_input.h"
#include "shr/ui/session.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(shr::fuzz::bytes(data, size));
  return shr::fuzz::run_reader([&] { shr::ui::parse_session(text, "input.session.json"); });
}
