#include "shr/common/nul_free.h"

#include <stdexcept>

#include "shr/common/excerpt.h"

namespace shr {

std::string nul_problem(const std::string& name) {
  if (name.find('\0') == std::string::npos) return {};
  return "holds a NUL byte: '" + excerpt(name, 200) + "'";
}

const std::string& nul_free(const std::string& what, const std::string& name) {
  if (const std::string problem = nul_problem(name); !problem.empty())
    throw std::invalid_argument(what + " " + problem);
  return name;
}

}  // namespace shr
