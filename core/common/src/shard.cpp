#include "shr/common/shard.h"

#include <stdexcept>

#include "shr/common/fnv1a.h"

namespace shr {

namespace {

// Plain digits within int's range ("+1", " 1", "1e2" and "" are no count); -1 otherwise.
int whole_number(const std::string& text) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stoi(text);
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  const int index = slash == std::string::npos ? -1 : whole_number(text.substr(0, slash));
  const int count = slash == std::string::npos ? -1 : whole_number(text.substr(slash + 1));
  if (index < 0 || count < 0)
    throw std::invalid_argument("'" + text + "' is not a shard I/N (whole numbers, e.g. 0/4)");
  if (count == 0) throw std::invalid_argument("'" + text + "' has no shards (N must be at least 1)");
  if (index >= count)
    throw std::invalid_argument("'" + text + "': the shards of " + std::to_string(count) + " are 0/" +
                                std::to_string(count) + " to " + std::to_string(count - 1) + "/" +
                                std::to_string(count));
  return {index, count};
}

std::string shard_text(const Shard& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

bool in_shard(const std::string& id, const Shard& shard) {
  return fnv1a(id) % static_cast<uint64_t>(shard.count) == static_cast<uint64_t>(shard.index);
}

}  // namespace shr
