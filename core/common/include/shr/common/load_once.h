// Files that many samples name (a detector's visibility model, its reference database),
// loaded once per path and kept for the process: thread-safe, never freed, so references
// into them stay valid.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace shr {

template <typename T, typename Load>
std::shared_ptr<const T> load_once(const std::string& path, Load load) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const T>> loaded;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& value = loaded[path];
  if (!value) value = std::make_shared<const T>(load(path));
  return value;
}

}  // namespace shr
