#include "shr/common/plugin.h"

#include "shr/common/asset_dir.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>

namespace shr {

namespace fs = std::filesystem;

std::vector<std::string> plugin_dirs() {
  std::vector<std::string> dirs;
  if (const char* dir = std::getenv("SHR_PLUGIN_DIR"); dir && *dir) dirs.emplace_back(dir);
  if (const std::string bin = executable_dir(); !bin.empty()) {
    dirs.push_back(bin);
    dirs.push_back((fs::path(bin) / SHR_PLUGINS_FROM_BIN).lexically_normal().string());
  }
  dirs.emplace_back(SHR_PLUGIN_BUILD_DIR);
  dirs.emplace_back(SHR_INSTALLED_PLUGIN_DIR);
  return dirs;
}

void* plugin_symbol(const std::string& file_name, const char* symbol) {
  static std::mutex mutex;
  static std::map<std::string, void*> handles;
  const std::lock_guard<std::mutex> lock(mutex);
  void*& handle = handles[file_name];
  if (!handle) {
    std::string tried;
    for (const std::string& dir : plugin_dirs()) {
      const fs::path path = fs::path(dir) / file_name;
      if (!fs::exists(path)) {
        tried += "\n  " + path.string() + ": not there";
        continue;
      }
      handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle) break;
      tried += "\n  " + path.string() + ": " + dlerror();
    }
    if (!handle)
      throw std::runtime_error("cannot load the plugin " + file_name + " (set SHR_PLUGIN_DIR to its folder):" + tried);
  }
  dlerror();
  void* entry = dlsym(handle, symbol);
  if (!entry) throw std::runtime_error("the plugin " + file_name + " has no entry point " + symbol);
  return entry;
}

std::string mapped_library(const std::string& name) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const size_t slash = line.rfind('/');
    if (slash != std::string::npos && line.find(name, slash) != std::string::npos)
      return line.substr(line.find('/'));
  }
  return {};
}

}  // namespace shr
