#include "shr/common/version.h"

#include <cstring>

#include "shr_version_info.h"  // generated in the build tree (cmake/ShrVersion.cmake)

namespace shr {

const char* shr_version() { return SHR_VERSION; }

const char* shr_commit() { return SHR_COMMIT; }

std::string shr_version_string() {
  std::string s = std::string(kToolName) + " " + shr_version();
  if (std::strcmp(shr_commit(), "unknown") != 0) s += std::string(" (commit ") + shr_commit() + ")";
  return s;
}

}  // namespace shr
