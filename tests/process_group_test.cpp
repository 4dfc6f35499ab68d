#include "shr/learn/process_group.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "ranks.h"
#include "test_support.h"

namespace shr {
namespace {

TEST(ProcessGroup, SumsAndBroadcastsOverTheRanks) {
  std::vector<std::vector<double>> sums(3);
  std::vector<std::vector<float>> broadcasts(3);
  test::run_ranks(3, [&](const ProcessGroup& g) {
    std::vector<double> v{1.0 + g.rank(), 10.0 * g.rank()};
    g.sum(v, "a test sum");
    std::vector<float> b{0.5f + g.rank(), -1.0f * g.rank()};
    g.broadcast(b.data(), b.size(), "a test broadcast");
    g.barrier("a test barrier");
    sums[g.rank()] = v, broadcasts[g.rank()] = b;
  });
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(sums[r], (std::vector<double>{6.0, 30.0})) << r;
    EXPECT_EQ(broadcasts[r], (std::vector<float>{0.5f, 0.0f})) << r;
  }
}

TEST(ProcessGroup, AGroupOfOneDoesNothing) {
  const ProcessGroup alone;
  std::vector<double> v{2.5};
  alone.sum(v, "nothing");
  EXPECT_EQ(v[0], 2.5);
  EXPECT_TRUE(alone.writes());
  EXPECT_TRUE(alone.owns(0) && alone.owns(7));
  EXPECT_EQ(alone.describe(), "");
}

TEST(ProcessGroup, ItemsGoRoundTheRanks) {
  std::vector<std::vector<size_t>> owned(2);
  test::run_ranks(2, [&](const ProcessGroup& g) {
    for (size_t k = 0; k < 5; ++k)
      if (g.owns(k)) owned[g.rank()].push_back(k);
  });
  EXPECT_EQ(owned[0], (std::vector<size_t>{0, 2, 4}));
  EXPECT_EQ(owned[1], (std::vector<size_t>{1, 3}));
}

TEST(ProcessGroup, ARankThatStopsStopsTheOthersWithAnError) {
  std::string error;
  test::run_ranks(2, [&](const ProcessGroup& g) {
    std::vector<double> v{1.0};
    g.sum(v, "the first sum");
    if (g.rank() == 1) return;  // leaves the run: its group closes its connections
    const auto start = std::chrono::steady_clock::now();
    error = test::error_message([&] {
      for (int k = 0; k < 100; ++k) g.sum(v, "summing the gradients");
    });
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(15));
  });
  EXPECT_NE(error.find("rank 0 of 2: summing the gradients failed ("), std::string::npos) << error;
  EXPECT_NE(error.find("another process of the run stopped"), std::string::npos) << error;
}

// A rank that stops answering (a stopped process, a hung node) is not waited for past the
// timeout: the others fail their next operation then, not when it exits.
TEST(ProcessGroup, ARankThatStopsAnsweringIsWaitedForOnlyUntilTheTimeout) {
  const int port = free_loopback_port();
  std::string error;
  double waited = 0;
  std::vector<std::thread> ranks;
  for (int r = 0; r < 2; ++r)
    ranks.emplace_back([&, r] {
      const ProcessGroup group(test::loopback(r, 2, port, 2));
      std::vector<double> v{1.0};
      group.sum(v, "the first sum");
      if (r == 1) {
        std::this_thread::sleep_for(std::chrono::seconds(6));
        return;
      }
      const auto start = std::chrono::steady_clock::now();
      error = test::error_message([&] { group.sum(v, "summing the gradients"); });
      waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
  for (std::thread& t : ranks) t.join();
  EXPECT_NE(error.find("rank 0 of 2: summing the gradients failed ("), std::string::npos) << error;
  EXPECT_GE(waited, 1.5);
  EXPECT_LT(waited, 5.0) << "waited for the rank, not for the timeout";
}

TEST(ProcessGroup, ARankAloneGivesUpAfterTheTimeout) {
  const auto start = std::chrono::steady_clock::now();
  const std::string error =
      test::error_message([&] { ProcessGroup(test::loopback(0, 2, free_loopback_port(), 2)); });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(error.find("rank 0 of 2: cannot join the run at 127.0.0.1:"), std::string::npos) << error;
  EXPECT_NE(error.find("within 2 s"), std::string::npos) << error;
  EXPECT_GE(seconds, 1.5);
  EXPECT_LT(seconds, 15);
}

TEST(ProcessGroup, SettingsComeFromTheEnvironmentTorchrunOrSlurmSets) {
  const auto with = [](std::vector<std::pair<const char*, const char*>> vars) {
    for (const char* v : {"RANK", "WORLD_SIZE", "SLURM_PROCID", "SLURM_NTASKS", "MASTER_ADDR",
                          "MASTER_PORT", "SHR_DIST_TIMEOUT"})
      unsetenv(v);
    for (auto [name, value] : vars) setenv(name, value, 1);
    return process_group_from_environment();
  };
  ProcessGroupSettings s = with({});
  EXPECT_EQ(s.world_size, 1);
  EXPECT_EQ(s.rank, 0);
  s = with({{"RANK", "2"}, {"WORLD_SIZE", "4"}, {"MASTER_ADDR", "node7"}, {"MASTER_PORT", "1234"},
            {"SHR_DIST_TIMEOUT", "30"}});
  EXPECT_EQ(s.rank, 2);
  EXPECT_EQ(s.world_size, 4);
  EXPECT_EQ(s.master_addr, "node7");
  EXPECT_EQ(s.master_port, 1234);
  EXPECT_EQ(s.timeout_seconds, 30);
  s = with({{"SLURM_PROCID", "1"}, {"SLURM_NTASKS", "2"}});
  EXPECT_EQ(s.rank, 1);
  EXPECT_EQ(s.world_size, 2);
  EXPECT_NE(test::error_message([&] { with({{"RANK", "4"}, {"WORLD_SIZE", "4"}}); })
                .find("RANK='4': not an integer in [0, 3]"),
            std::string::npos);
  EXPECT_NE(test::error_message([&] { with({{"MASTER_PORT", "http"}}); })
                .find("MASTER_PORT='http': not an integer in [1, 65535]"),
            std::string::npos);
  with({});
}

}  // namespace
}  // namespace shr
