// --shard I/N for the commands that go through a dataset's entries (register, maps,
// reconstruct): each entry is in the shard of its sample id (shard.h), so that N jobs, each
// with its own I, go through every entry exactly once between them.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "shr/common/shard.h"

namespace shr::app {

// Adds --shard to `command`, `what` saying what the shard does ("Register only ...").
CLI::Option* add_shard_option(CLI::App& command, std::optional<Shard>& shard, const std::string& what);

// The id an entry is assigned to a shard by: the sample's id, or for an entry whose id does not
// read (a photo, a broken entry) its file name; the shard it falls in reports what is wrong.
std::string sharding_id(const std::string& entry);

// The places in `entries` of those `shard` takes (every place without one).
std::vector<int> entries_of(const std::vector<std::string>& entries, const std::optional<Shard>& shard,
                            int threads);

}  // namespace shr::app
