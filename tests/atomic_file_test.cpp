#include "shr/common/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int files_in(const fs::path& dir) {
  return static_cast<int>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFile, ReplacesTheFileWithWhatWasWritten) {
  const auto dir = test::scratch_dir();
  const fs::path file = dir / "a.txt";
  test::write_text(file, "old contents, longer than the new");
  write_file_atomically(file.string(), [](std::ostream& out) { out << "new"; });
  EXPECT_EQ(contents(file), "new");
  EXPECT_EQ(files_in(dir), 1) << "no temporary file is left beside it";
}

TEST(AtomicFile, AWriterThatFailsHalfWayLeavesTheOriginalIntact) {
  const auto dir = test::scratch_dir();
  const fs::path file = dir / "a.txt";
  test::write_text(file, "the original");
  const auto fail_half_way = [](std::ostream& out) {
    out << "half of the new";
    throw std::runtime_error("the serialiser failed");
  };
  EXPECT_EQ(test::error_message([&] { write_file_atomically(file.string(), fail_half_way); }),
            "the serialiser failed");
  EXPECT_EQ(contents(file), "the original");
  EXPECT_EQ(files_in(dir), 1) << "the temporary file is removed";
}

TEST(AtomicFile, AFailedRenameLeavesTheTargetAndNoTemporaryFile) {
  const auto dir = test::scratch_dir();
  const fs::path target = dir / "a folder";
  fs::create_directory(target);
  test::write_text(target / "inside.txt", "kept");
  const std::string error = test::error_message(
      [&] { write_file_atomically(target.string(), [](std::ostream& out) { out << "x"; }); });
  EXPECT_EQ(error.rfind(target.string() + ": cannot write (", 0), 0u) << error;
  EXPECT_EQ(contents(target / "inside.txt"), "kept");
  EXPECT_EQ(files_in(dir), 1);
}

TEST(AtomicFile, AMissingFolderIsNamed) {
  const auto dir = test::scratch_dir();
  const std::string nowhere = (dir / "missing" / "a.txt").string();
  const std::string error = test::error_message(
      [&] { write_file_atomically(nowhere, [](std::ostream& out) { out << "x"; }); });
  EXPECT_EQ(error.rfind(nowhere + ": cannot write", 0), 0u) << error;
}

// Symbolic links planted at every name the writer used to pick (NAME.tmp-PID-N, this process's
// PID, N up to 255), each to a victim outside: the victim keeps its contents, and the file
// written is a regular file, not one of the links.
TEST(AtomicFile, LinksPlantedAtTemporaryNamesAreNeverFollowed) {
  const auto dir = test::scratch_dir();
  const fs::path victim = dir / "outside" / "victim.txt";
  fs::create_directories(victim.parent_path());
  test::write_text(victim, "the victim's");
  fs::create_directory(dir / "ds");
  const fs::path file = dir / "ds" / "a.txt";
  for (int n = 0; n < 256; ++n)
    fs::create_symlink(victim, file.string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(n));
  write_file_atomically(file.string(), [](std::ostream& out) { out << "new"; });
  write_via_temporary_path(file.string(), [](const std::string& t) { test::write_text(t, "newer"); });
  EXPECT_EQ(contents(victim), "the victim's");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(file)));
  EXPECT_EQ(contents(file), "newer");
}

mode_t mode_of(const fs::path& p) {
  struct stat st {};
  ::stat(p.c_str(), &st);
  return st.st_mode & 07777;
}

TEST(AtomicFile, TheReplacementKeepsTheFilesMode) {
  const auto dir = test::scratch_dir();
  for (const mode_t mode : {0600, 0640, 0755}) {
    const fs::path file = dir / ("m" + std::to_string(mode));
    test::write_text(file, "old");
    ASSERT_EQ(::chmod(file.c_str(), mode), 0);
    write_file_atomically(file.string(), [](std::ostream& out) { out << "new"; });
    EXPECT_EQ(mode_of(file), mode);
    EXPECT_EQ(contents(file), "new");
  }
}

// A file this user could not write in place is refused, in a folder anyone may write: a 0444
// file of another user (root's, when the test runs as root: the writer then runs as nobody),
// or this user's own 0444 file otherwise.
TEST(AtomicFile, AFileThisUserCouldNotWriteInPlaceIsRefused) {
  const auto dir = test::scratch_dir();
  ASSERT_EQ(::chmod(dir.c_str(), 0777), 0);
  const fs::path file = dir / "README.md";
  test::write_text(file, "the owner's");
  ASSERT_EQ(::chmod(file.c_str(), 0444), 0);
  const auto attempt = [&] {
    return test::error_message([&] { write_file_atomically(file.string(), [](std::ostream& out) { out << "x"; }); });
  };
  if (::geteuid() == 0) {
    const pid_t child = ::fork();
    if (child == 0) {
      if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(3);
      ::_exit(attempt().find("not writable by this user") != std::string::npos ? 0 : 1);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "nobody replaced root's 0444 file";
    struct stat st {};
    ::stat(file.c_str(), &st);
    EXPECT_EQ(st.st_uid, 0u);
    // Root may write it in place, so root's rewrite replaces it, keeping its mode.
    write_file_atomically(file.string(), [](std::ostream& out) { out << "root's"; });
    EXPECT_EQ(mode_of(file), 0444u);
  } else {
    EXPECT_NE(attempt().find("not writable by this user"), std::string::npos);
  }
  EXPECT_NE(contents(file), "x");
  EXPECT_EQ(files_in(dir), 1);
}

TEST(AtomicFile, RootsRewriteKeepsTheOwner) {
  if (::geteuid() != 0) GTEST_SKIP() << "only root can give a file to another user";
  const auto dir = test::scratch_dir();
  const fs::path file = dir / "a.pts";
  test::write_text(file, "old");
  ASSERT_EQ(::chown(file.c_str(), 65534, 65534), 0);
  write_file_atomically(file.string(), [](std::ostream& out) { out << "new"; });
  struct stat st {};
  ::stat(file.c_str(), &st);
  EXPECT_EQ(st.st_uid, 65534u);
  EXPECT_EQ(st.st_gid, 65534u);
}

// What killed writers left (NAME.tmp-PID-R of a PID that is gone) is removed; a live
// process's temporaries are not.
TEST(AtomicFile, TheTemporariesOfDeadWritersAreRemoved) {
  const auto dir = test::scratch_dir();
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // its PID is now free
  const std::string dead = "README.md.tmp-" + std::to_string(child) + "-123";
  const std::string mine = "README.md.tmp-" + std::to_string(::getpid()) + "-456";
  test::write_text(dir / dead, "left");
  test::write_text(dir / mine, "being written");
  test::write_text(dir / "README.md", "kept");
  fs::create_directory(dir / ("checkpoint.tmp-" + std::to_string(child) + "-9"));
  EXPECT_EQ(remove_dead_writers_temporaries(dir.string()), 2);
  EXPECT_FALSE(fs::exists(dir / dead));
  EXPECT_TRUE(fs::exists(dir / mine));
  EXPECT_EQ(contents(dir / "README.md"), "kept");
}

}  // namespace
}  // namespace shr
