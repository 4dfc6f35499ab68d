#include "shr/common/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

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

}  // namespace
}  // namespace shr
