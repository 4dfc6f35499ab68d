// A share printed as a table cell: "12.5%", or "-" when there is none.
#pragma once

#include <cstdio>
#include <optional>
#include <string>

namespace shr::app {

inline std::string percent(const std::optional<float>& share) {
  if (!share) return "-";
  char text[16];
  std::snprintf(text, sizeof text, "%.1f%%", 100 * *share);
  return text;
}

}  // namespace shr::app
