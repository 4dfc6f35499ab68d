// Helpers of the viewer's tests.
#pragma once

#include <memory>

#include "shr/ui/sample_source.h"
#include "test_support.h"

namespace shr::test {

// The viewer's built-in default source (the synthetic world's default sample), or null when
// the default model is not installed.
inline std::unique_ptr<ui::GeneratorSource> default_sample_source() {
  auto model = default_model();
  if (!model) return nullptr;
  return std::make_unique<ui::GeneratorSource>(std::move(*model), "default",
                                               ui::default_generator_config(),
                                               ui::kDefaultSampleSeed);
}

}  // namespace shr::test
