// Writers killed part-way (SIGKILL of a child process at random points, many times): what is
// left is the old file or the new one, never a torn one; an entry of a dataset is the old
// entry, the new one or none (with its leftovers found), never new pixels under old truth.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "shr/common/atomic_file.h"
#include "shr/data/dataset_folder.h"
#include "shr/data/npy.h"
#include "shr/data/sample_io.h"
#include "shr/synthetic/synthetic_world.h"
#include "test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;

constexpr int kKills = 40;

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs `write(generation)` for generations 1, 2, ... in a child process, kills it after a
// random 0-30 ms, and calls `check` on what is left; `kKills` times.
void kill_writer_repeatedly(const std::function<void(int)>& write, const std::function<void()>& check) {
  std::mt19937 random(7);
  for (int kill = 0; kill < kKills; ++kill) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (int generation = 1;; ++generation) write(generation);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(random() % 30000));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    check();
  }
}

TEST(InterruptedWrites, AKilledFileWriterLeavesTheOldFileOrTheNew) {
  const fs::path file = test::scratch_dir() / "big.bin";
  const auto text = [](int generation) { return std::string(1 << 21, static_cast<char>('a' + generation % 26)); };
  write_file_atomically(file.string(), [&](std::ostream& out) { out << text(0); });
  kill_writer_repeatedly(
      [&](int g) { write_file_atomically(file.string(), [&](std::ostream& out) { out << text(g); }); },
      [&] {
        const std::string now = contents(file);
        ASSERT_EQ(now.size(), size_t{1} << 21) << "a torn file";
        EXPECT_EQ(now.find_first_not_of(now[0]), std::string::npos) << "two generations mixed";
      });
}

TEST(InterruptedWrites, AKilledNpyWriterLeavesAWholeArray) {
  const fs::path file = test::scratch_dir() / "maps.npy";
  const auto array = [](int generation) {
    NpyArray a;
    a.shape = {21, 80, 80};
    a.data.assign(21 * 80 * 80, static_cast<float>(generation));
    return a;
  };
  write_npy(file.string(), array(0));
  kill_writer_repeatedly([&](int g) { write_npy(file.string(), array(g)); }, [&] {
    const NpyArray a = read_npy(file.string());  // throws on a truncated file
    ASSERT_EQ(a.data.size(), size_t{21 * 80 * 80});
    EXPECT_EQ(a.data.front(), a.data.back()) << "two generations mixed";
  });
}

TEST(InterruptedWrites, AKilledFolderWriterLeavesTheOldCheckpointOrTheNew) {
  const fs::path dir = test::scratch_dir(), checkpoint = dir / "checkpoint";
  const auto write = [&](int g) {
    write_folder_atomically(checkpoint.string(), [&](const std::string& staging) {
      for (const char* name : {"policy.npy", "optimizer.pt", "state.json"})
        write_file_atomically((fs::path(staging) / name).string(),
                              [&](std::ostream& out) { out << std::string(1 << 19, static_cast<char>('a' + g % 26)); });
    });
  };
  write(0);
  kill_writer_repeatedly(write, [&] {
    const std::string state = contents(checkpoint / "state.json");
    ASSERT_EQ(state.size(), size_t{1} << 19) << "the checkpoint lost its state";
    EXPECT_EQ(contents(checkpoint / "policy.npy"), state) << "weights of another epoch than the state";
    EXPECT_EQ(contents(checkpoint / "optimizer.pt"), state);
  });
  write(1);  // the next write clears what killed writers left beside it
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename(), "checkpoint") << "left behind: " << e.path();
}

TEST(InterruptedWrites, AKilledPairWriterLeavesTheOldPairOrTheNew) {
  // A description "GENERATION NAME" and the data it names, as a policy's manifest and weights.
  const fs::path dir = test::scratch_dir(), description = dir / "policy.json";
  const auto write = [&](int g) {
    const char fill = static_cast<char>('a' + g % 26);
    write_described_file(
        description.string(), ".npy",
        [&](const std::string& temporary) {
          write_file_atomically(temporary, [&](std::ostream& out) { out << std::string(1 << 20, fill); });
        },
        [&](const std::string& name) {
          write_file_atomically(description.string(), [&](std::ostream& out) { out << fill << " " << name; });
        });
  };
  write(0);
  kill_writer_repeatedly(write, [&] {
    const std::string text = contents(description);
    ASSERT_GT(text.size(), 2u);
    const std::string data = contents(dir / text.substr(2));
    ASSERT_EQ(data.size(), size_t{1} << 20) << "the description names missing or torn data";
    EXPECT_EQ(data.find_first_not_of(text[0]), std::string::npos) << "data of another generation";
  });
  write(1);  // the next write removes what killed writers left, and the older data
  int files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_FALSE(is_temporary_file_name(e.path().filename().string())) << e.path();
  }
  EXPECT_EQ(files, 2);
}

// A sample whose pixels, maps and truth all carry `generation`, to find a mixed entry.
Sample generation_sample(const Sample& base, int generation) {
  Sample s = base;
  s.image.setTo(cv::Scalar::all(generation * 40 % 256));
  for (auto* maps : {&s.fp_maps, &s.nfp_maps})
    for (cv::Mat& m : (*maps)->maps) m.setTo(generation * 1e-3f);  // a confidence stays in [0, 1]
  s.truth->fps.setConstant(static_cast<float>(generation));
  return s;
}

int generation_of(const Sample& s) { return static_cast<int>(s.truth->fps(0, 0)); }

TEST(InterruptedWrites, AKilledSampleWriterLeavesTheOldEntryTheNewOrNone) {
  const auto model = test::default_model();
  if (!model) GTEST_SKIP() << "the default model is not installed";
  SynthConfig c;
  c.image = {256, 256};
  c.maps = {80, 80};
  const Sample base = synthesize(*model, "default", c, 5, 3);
  const fs::path dir = test::scratch_dir();
  const std::string entry = write_sample(dir.string(), generation_sample(base, 0));
  int absent = 0;
  kill_writer_repeatedly([&](int g) { write_sample(dir.string(), generation_sample(base, g)); }, [&] {
    if (!fs::exists(entry)) {
      ++absent;
      EXPECT_FALSE(torn_write_leftovers(dir.string()).empty()) << "validate must see the torn write";
      write_sample(dir.string(), generation_sample(base, 0));
      return;
    }
    const Sample s = read_sample(entry);
    const int g = generation_of(s);
    EXPECT_EQ(s.image.at<cv::Vec3b>(0, 0)[0], g * 40 % 256) << "pixels of another generation than the truth";
    EXPECT_EQ(s.nfp_maps->maps.back().at<float>(0, 0), g * 1e-3f) << "maps of another generation";
    EXPECT_EQ(s.fp_maps->maps.front().at<float>(0, 0), g * 1e-3f);
  });
  std::printf("entry absent after %d of %d kills\n", absent, kKills);
}

}  // namespace
}  // namespace shr
