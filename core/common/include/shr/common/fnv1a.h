// FNV-1a, 64-bit (Fowler-Noll-Vo): a hash of bytes that is the same on every machine and in
// every run, for naming a file's contents and assigning samples to shards. No security rests
// on it.
#pragma once

#include <cstdint>
#include <string_view>

namespace shr {

inline constexpr uint64_t kFnv1aOffsetBasis = 14695981039346656037ull;

// The hash of `bytes`, continuing from `state` (the hash of the bytes before them).
constexpr uint64_t fnv1a(std::string_view bytes, uint64_t state = kFnv1aOffsetBasis) {
  for (const char c : bytes) state = (state ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return state;
}

}  // namespace shr
