#include "training_log.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "shr/common/csv.h"
#include "test_support.h"

namespace shr {
namespace {

std::string contents(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

constexpr char kHeader[] =
    "epoch,seconds,train_reward,train_gain,train_best,validation_reward,validation_gain,validation_best\n";

TEST(TrainingLog, ResumingDropsATornRowAndTheRowsPastTheCheckpoint) {
  const auto path = test::scratch_dir() / "training.csv";
  // Epochs 1-3 logged, the checkpoint after epoch 2 (killed before its write), then a torn
  // append of epoch 4 (killed mid-line).
  test::write_text(path, std::string(kHeader) + "1,2,0.1,0.1,0.2,,,\n2,2,0.2,0.1,0.3,,,\n3,2,0.3,0.1,0.4,,,\n4,2,0.");
  app::TrainingLog log(path.string(), 2, true);
  log.add(3, "5,0.35,0.1,0.45,0.3,0.1,0.4");
  EXPECT_EQ(contents(path), std::string(kHeader) + "1,2,0.1,0.1,0.2,,,\n2,2,0.2,0.1,0.3,,,\n3,5,0.35,0.1,0.45,0.3,0.1,0.4\n");
  EXPECT_EQ(read_csv_file(path.string()).rows.size(), 3u) << "what shr report --training reads";
}

TEST(TrainingLog, ANewRunStartsANewLog) {
  const auto path = test::scratch_dir() / "training.csv";
  test::write_text(path, std::string(kHeader) + "1,2,0.1,0.1,0.2,,,\n");
  app::TrainingLog log(path.string(), 0, false);
  log.add(1, "3,0.5,0.1,0.6,,,");
  EXPECT_EQ(contents(path), std::string(kHeader) + "1,3,0.5,0.1,0.6,,,\n");
}

}  // namespace
}  // namespace shr
