#include "shr/data/validation_split.h"

#include <cstdint>

#include "shr/common/seed_mix.h"

namespace shr {

bool in_validation_split(const std::string& id, float fraction) {
  const std::string photo = id.substr(0, id.rfind('_'));
  uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : photo) h = (h ^ c) * 1099511628211ull;
  return static_cast<double>(seed_mix(h, 0) >> 11) / static_cast<double>(1ull << 53) < fraction;
}

}  // namespace shr
