#include "shr/common/asset_dir.h"

#include <cstdlib>

namespace shr {

std::string asset_dir() {
  const char* dir = std::getenv("SHR_ASSET_DIR");
  return dir && *dir ? dir : SHR_SOURCE_ASSET_DIR;
}

}  // namespace shr
