#include "shr/common/asset_dir.h"

#include <cstdlib>
#include <filesystem>

namespace shr {

namespace fs = std::filesystem;

std::string executable_dir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? std::string() : exe.parent_path().string();
}

std::string asset_dir() {
  if (const char* dir = std::getenv("SHR_ASSET_DIR"); dir && *dir) return dir;
  std::error_code error;
  if (const std::string bin = executable_dir(); !bin.empty()) {
    const fs::path installed = (fs::path(bin) / SHR_ASSETS_FROM_BIN).lexically_normal();
    if (fs::is_directory(installed, error)) return installed.string();
  }
  if (fs::is_directory(SHR_SOURCE_ASSET_DIR, error)) return SHR_SOURCE_ASSET_DIR;
  return SHR_INSTALLED_ASSET_DIR;
}

}  // namespace shr
