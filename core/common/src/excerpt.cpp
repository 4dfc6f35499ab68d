#include "shr/common/excerpt.h"

#include <cstdio>

namespace shr {

std::string excerpt(const std::string& text, size_t max) {
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    char escaped[5];
    std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
    const std::string piece = byte >= 0x20 && byte < 0x7f ? std::string(1, c) : std::string(escaped);
    if (out.size() + piece.size() > max) return out + "...";
    out += piece;
  }
  return out;
}

}  // namespace shr
