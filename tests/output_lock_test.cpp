#include "shr/data/output_lock.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "shr/data/dataset_folder.h"
#include "test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;

std::string host() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  return name;
}

// A lock file as another run would leave it: of process `pid` on `on`, with `settings`.
void plant_lock(const fs::path& dir, long pid, const std::string& settings,
                const std::string& on = host()) {
  test::write_text(dir / (".shr-lock." + on + "." + std::to_string(pid)),
                   "{\"format\": \"shr-lock\", \"version\": 1, \"settings\": \"" + settings +
                       "\", \"command\": \"shr maps a.jpg --out d\", \"host\": \"" + on +
                       "\", \"pid\": " + std::to_string(pid) +
                       ", \"started\": \"2026-12-25T06:00:00Z\"}");
}

pid_t a_dead_process() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

TEST(OutputLock, ARunHoldsTheFolderWhileItLivesAndLeavesNothing) {
  const fs::path dir = test::scratch_dir() / "out";
  {
    const OutputLock lock("--out", dir.string(), "a", "shr maps a.jpg --out out");
    EXPECT_TRUE(fs::exists(lock.path()));
    EXPECT_TRUE(is_output_lock_name(fs::path(lock.path()).filename().string()));
    EXPECT_TRUE(is_fresh_output_folder("--out", dir.string())) << "a lock is no user's file";
    const OutputLock same_run("--out", dir.string(), "a", "shr maps a.jpg --out out --shard 1/2");
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(OutputLock, AnotherLiveRunIsNamedAndKeepsThisOneOut) {
  const fs::path dir = test::scratch_dir();
  plant_lock(dir, ::getppid(), "b");  // a process that lives
  const std::string error = test::error_message(
      [&] { OutputLock("--out", dir.string(), "a", "shr maps b.jpg --out d"); });
  EXPECT_EQ(error,
            "--out " + dir.string() +
                ": another run is writing into this folder (shr maps a.jpg --out d, process " +
                std::to_string(::getppid()) + " on " + host() +
                ", since 2026-12-25T06:00:00Z); wait for it to finish, or choose another folder");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
      << "its own lock is gone";
  // Another host's run cannot be asked whether it lives: its lock file is named, to remove.
  fs::remove_all(dir), fs::create_directories(dir);
  plant_lock(dir, 1, "b", "elsewhere");
  EXPECT_NE(
      test::error_message([&] { OutputLock("--out", dir.string(), "a", "shr maps"); })
          .find(
              "on elsewhere, since 2026-12-25T06:00:00Z); wait for it to finish, or choose another "
              "folder (if that run is gone, remove " +
              (dir / ".shr-lock.elsewhere.1").string() + ")"),
      std::string::npos);
}

TEST(OutputLock, ADeadRunsLockAndTemporariesAreRemoved) {
  const fs::path dir = test::scratch_dir();
  const pid_t dead = a_dead_process();
  plant_lock(dir, dead, "b");
  test::write_text(dir / ("000001.png.tmp-" + std::to_string(dead) + "-77"), "torn");
  test::write_text(dir / "corrupt", "");
  { const OutputLock lock("--out", dir.string(), "a", "shr maps"); }
  EXPECT_FALSE(fs::exists(dir / (".shr-lock." + host() + "." + std::to_string(dead))));
  EXPECT_FALSE(fs::exists(dir / ("000001.png.tmp-" + std::to_string(dead) + "-77")));
  EXPECT_TRUE(fs::exists(dir / "corrupt"));
}

TEST(OutputLock, ALockFileThatIsNoLockIsNamed) {
  const fs::path dir = test::scratch_dir();
  test::write_text(dir / ".shr-lock.x.1", "not json");
  const std::string error =
      test::error_message([&] { OutputLock("--out", dir.string(), "a", "shr maps"); });
  EXPECT_NE(error.find(".shr-lock.x.1"), std::string::npos) << error;
  EXPECT_NE(error.find("remove it if no run is writing"), std::string::npos) << error;
}

}  // namespace
}  // namespace shr
