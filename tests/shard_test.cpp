#include "shr/common/shard.h"

#include <gtest/gtest.h>

#include <string>

#include "shr/common/fnv1a.h"
#include "test_support.h"

namespace shr {
namespace {

// The published 64-bit FNV-1a test vectors (Fowler, Noll, Vo: "FNV-1a 64-bit").
TEST(Fnv1a, GivesThePublishedHashes) {
  EXPECT_EQ(fnv1a(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a("foobar"), 0x85944171f73967e8ull);
  EXPECT_EQ(fnv1a("bar", fnv1a("foo")), fnv1a("foobar"));  // continued, as over a file's chunks
}

TEST(Shard, ReadsIOfN) {
  const Shard s = parse_shard("2/4");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(shard_text(s), "2/4");
  EXPECT_EQ(shard_text(parse_shard("0/1")), "0/1");
}

TEST(Shard, RefusesWhatIsNoShard) {
  EXPECT_EQ(test::error_message([] { parse_shard("3/2"); }), "'3/2': the shards of 2 are 0/2 to 1/2");
  EXPECT_EQ(test::error_message([] { parse_shard("0/0"); }), "'0/0' has no shards (N must be at least 1)");
  for (const char* text : {"a/b", "-1/2", "1", "/2", "1/", "+1/2", "1/2/3", " 1/2", "1e1/20", "9999999999/2"})
    EXPECT_EQ(test::error_message([&] { parse_shard(text); }),
              "'" + std::string(text) + "' is not a shard I/N (whole numbers, e.g. 0/4)")
        << text;
}

// 0xaf63dc4c8601ec8c is even and 1 modulo 3.
TEST(Shard, TakesTheIdsWhoseHashIsIModuloN) {
  EXPECT_TRUE(in_shard("a", {0, 2}));
  EXPECT_FALSE(in_shard("a", {1, 2}));
  EXPECT_TRUE(in_shard("a", {1, 3}));
  EXPECT_TRUE(in_shard("a", {0, 1}));
}

TEST(Shard, PutsEveryIdInExactlyOneShard) {
  for (int n = 1; n <= 5; ++n) {
    std::vector<int> sizes(n);
    for (int i = 0; i < 300; ++i) {
      int shards = 0;
      for (int k = 0; k < n; ++k)
        if (in_shard("sample" + std::to_string(i), {k, n})) ++shards, ++sizes[k];
      EXPECT_EQ(shards, 1) << i << " of " << n;
    }
    for (int size : sizes) EXPECT_GT(size, 300 / n / 2) << n;  // roughly even, none empty
  }
}

}  // namespace
}  // namespace shr
