// libFuzzer target: the review CSV's reader (the flags and notes a review keeps), from text.
#include "fuzz_input.h"
#include "shr/data/review_flags.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(shr::fuzz::bytes(data, size));
  return shr::fuzz::run_reader([&] { shr::parse_review_flags(text, "shr-review.csv"); });
}
