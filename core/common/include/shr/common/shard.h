// One of N shards of a dataset run (`shr register --shard I/N`, a cluster's array job): the
// samples it takes are those whose id's FNV-1a hash is I modulo N, so that which shard a
// sample falls in depends on nothing but its id (not the listing's order, the machine or the
// thread count).
#pragma once

#include <string>

namespace shr {

struct Shard {
  int index = 0, count = 1;  // 0 <= index < count
};

// "I/N" with whole numbers 0 <= I < N; throws std::invalid_argument saying what is wrong.
Shard parse_shard(const std::string& text);
std::string shard_text(const Shard& shard);

bool in_shard(const std::string& id, const Shard& shard);

}  // namespace shr
