#include "shr/data/dataset_folder.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "shr/data/sample_io.h"
#include "shr/synthetic/synthetic_world.h"
#include "test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

Sample small_sample(int index) {
  const auto model = test::default_model();
  if (!model) return {};
  SynthConfig c;
  c.image = {64, 64};
  c.maps = {16, 16};
  return synthesize(*model, "default", c, 5, index);
}

std::string name(const std::string& path) { return fs::path(path).filename().string(); }

TEST(DatasetFolder, FindsWhatAnInterruptedWriteLeft) {
  if (small_sample(0).image.empty()) GTEST_SKIP() << "the default model is not installed";
  const fs::path dir = test::scratch_dir();
  write_sample(dir.string(), small_sample(0));
  write_sample(dir.string(), small_sample(1));
  EXPECT_TRUE(torn_write_leftovers(dir.string()).empty()) << "whole entries leave nothing";
  fs::remove(dir / "000001.json");  // a rewrite killed after removing the old JSON
  test::write_text(dir / "000000.json.tmp-123-4", "{\"format\": \"shr-sa");
  test::write_text(dir / "notes.txt", "the user's");
  std::vector<std::string> names;
  for (const std::string& f : torn_write_leftovers(dir.string())) names.push_back(name(f));
  EXPECT_EQ(names, (std::vector<std::string>{"000000.json.tmp-123-4", "000001.fp.npy", "000001.nfp.npy",
                                             "000001.png"}));
}

TEST(DatasetFolder, AFolderOf300WFilesHasNoLeftovers) {
  const fs::path dir = test::scratch_dir();
  test::write_text(dir / "a.pts", "version: 1\n");
  test::write_text(dir / "b.jpg", "an image without landmarks is no leftover");
  EXPECT_TRUE(torn_write_leftovers(dir.string()).empty());
}

TEST(DatasetFolder, RemovesOnlyTheEntriesNotKeptAndNothingElse) {
  if (small_sample(0).image.empty()) GTEST_SKIP() << "the default model is not installed";
  const fs::path dir = test::scratch_dir();
  const std::string kept = write_sample(dir.string(), small_sample(0));
  write_sample(dir.string(), small_sample(1));
  write_sample(dir.string(), small_sample(2));
  test::write_text(dir / "mine.png", "the user's");
  test::write_text(dir / "broken.json", "{ not json");
  EXPECT_EQ(remove_entries_except(dir.string(), {kept}), 2);
  std::set<std::string> left;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) left.insert(e.path().filename().string());
  EXPECT_EQ(left, (std::set<std::string>{"000000.json", "000000.png", "000000.fp.npy", "000000.nfp.npy",
                                         "mine.png", "broken.json"}));
}

TEST(DatasetFolder, ASampleReplacesOnlyItsOwnFiles) {
  if (small_sample(0).image.empty()) GTEST_SKIP() << "the default model is not installed";
  const fs::path dir = test::scratch_dir() / "data", users = dir.parent_path() / "users";
  fs::create_directories(dir);
  const auto error = [&](const std::string& id) {
    return test::error_message([&] { check_sample_destination("folder", dir.string(), id); });
  };
  EXPECT_EQ(error("000000"), "(no error)") << "an empty folder";
  write_sample(dir.string(), small_sample(0));
  EXPECT_EQ(error("000000"), "(no error)") << "its own files";
  test::write_text(dir / "000001.png", "the user's");
  EXPECT_EQ(error("000001"),
            (dir / "000001.png").string() +
                ": is no file of sample 000001's entry; a sample replaces only its own files");
  test::write_text(dir / "000002.json", "{\"notes\": 1}");
  EXPECT_EQ(error("000002"),
            (dir / "000002.json").string() +
                ": is no file of sample 000002's entry; a sample replaces only its own files");
  fs::create_directories(users);
  test::write_text(users / "notes.txt", "the user's");
  EXPECT_EQ(
      test::error_message([&] { check_sample_destination("folder", users.string(), "000000"); }),
      "folder " + users.string() +
          ": holds files that are not a dataset in the sample format; choose an empty folder");
}

TEST(DatasetFolder, AnEntryNamingAFileOutsideItsFolderIsRefused) {
  if (small_sample(0).image.empty()) GTEST_SKIP() << "the default model is not installed";
  const fs::path dir = test::scratch_dir() / "data";
  fs::create_directories(dir);
  const std::string path = write_sample(dir.string(), small_sample(0));
  fs::copy_file(dir / "000000.png", dir.parent_path() / "outside.png");
  json doc = json::parse(std::ifstream(path));
  for (const std::string& outside : {std::string("../outside.png"), (dir.parent_path() / "outside.png").string()}) {
    doc["image"]["file"] = outside;
    std::ofstream(path) << doc.dump();
    EXPECT_EQ(test::error_message([&] { read_sample(path); }),
              path + ": field 'image.file' names " + outside +
                  ", outside the dataset folder (set SHR_ALLOW_OUTSIDE_PATHS=1 to allow it)");
    ::setenv(kAllowOutsidePaths, "1", 1);
    EXPECT_EQ(read_sample(path).image.cols, 64) << "the user allowed it";
    ::unsetenv(kAllowOutsidePaths);
  }
  doc["image"]["file"] = "000000.png";
  doc["maps"]["nfp"]["file"] = "../../000000.nfp.npy";
  std::ofstream(path) << doc.dump();
  EXPECT_NE(test::error_message([&] { read_sample(path); }).find("field 'maps.nfp.file' names ../../000000.nfp.npy, outside"),
            std::string::npos);
}

}  // namespace
}  // namespace shr
