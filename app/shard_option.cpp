#include "shard_option.h"

#include <filesystem>
#include <stdexcept>

#include "shr/common/parallel.h"
#include "shr/data/sample_io.h"

namespace shr::app {

namespace {

// --shard's values: "I/N" with 0 <= I < N (shard.h).
const CLI::Validator kShardValue(
    [](std::string& text) -> std::string {
      try {
        parse_shard(text);
        return {};
      } catch (const std::invalid_argument& e) {
        return e.what();
      }
    },
    "I/N");

}  // namespace

CLI::Option* add_shard_option(CLI::App& c, std::optional<Shard>& shard, const std::string& what) {
  return c.add_option_function<std::string>("--shard", [&shard](const std::string& text) { shard = parse_shard(text); },
                                            what)
      ->type_name("I/N")
      ->check(kShardValue);
}

std::string sharding_id(const std::string& entry) {
  try {
    return entry_id(entry);
  } catch (const std::exception&) {
    return std::filesystem::path(entry).filename().string();
  }
}

std::vector<int> entries_of(const std::vector<std::string>& entries, const std::optional<Shard>& shard,
                            int threads) {
  std::vector<char> taken(entries.size(), 1);
  if (shard)
    parallel_for(static_cast<int>(entries.size()), threads,
                 [&](int i) { taken[i] = in_shard(sharding_id(entries[i]), *shard); });
  std::vector<int> places;
  for (size_t i = 0; i < entries.size(); ++i)
    if (taken[i]) places.push_back(static_cast<int>(i));
  return places;
}

}  // namespace shr::app
