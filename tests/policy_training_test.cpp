#include "shr/learn/policy_training.h"

#include <gtest/gtest.h>

#include "ranks.h"
#include "shr/synthetic/synthetic_world.h"
#include "test_support.h"

namespace shr {
namespace {

TEST(TorchPolicy, AgreesWithTheDependencyFreeNetworkTo1e5) {
  const PolicyNetworkWeights w = PolicyNetworkWeights::initial({}, 42);
  std::mt19937_64 rng(7);
  std::bernoulli_distribution bit(0.3);
  std::normal_distribution<float> z(0, 1);
  std::vector<Eigen::VectorXf> states;
  for (int t = 0; t < 30; ++t) {  // a run of T1 states like τ: bits, then z-scores
    Eigen::VectorXf s(kStateSize);
    for (int k = 0; k < kStateSize; ++k) s[k] = k < 506 ? (bit(rng) ? 1.0f : 0.0f) : z(rng);
    states.push_back(s);
  }
  const auto reference = torch_policy_probabilities(w, states);
  PolicyNetwork net(w);
  float worst = 0;
  for (size_t t = 0; t < states.size(); ++t) {
    const auto p = net.step(states[t]);
    for (int a = 0; a < kNumActions; ++a) worst = std::max(worst, std::abs(p[a] - reference[t][a]));
  }
  EXPECT_LT(worst, 1e-5f);
}

TEST(ReinforceAdvantages, PreviousScoreBaselineCreditsEachMoveWithItsOwnRise) {
  ReinforceParams p;
  p.discount = 0;
  p.baseline = ReinforceParams::Baseline::PreviousScore;
  // Rises over the score before each move: run 0 (0.1, 0.2, -0.1), run 1 (-0.1, 0, 0.1); the
  // per-step means (0, 0.1, 0) leave ±0.1 everywhere, ±1 once divided by their deviation.
  const auto adv = reinforce_advantages({{0.1f, 0.3f, 0.2f}, {-0.1f, -0.1f, 0.0f}}, 3, p);
  const std::vector<double> expected{1, -1, 1, -1, -1, 1};  // [t * runs + run]
  ASSERT_EQ(adv.size(), expected.size());
  for (size_t k = 0; k < adv.size(); ++k) EXPECT_NEAR(adv[k], expected[k], 1e-5) << k;
}

TEST(ReinforceAdvantages, RewardToGoAndBestSoFarRewards) {
  ReinforceParams p;
  p.discount = 1;
  p.baseline = ReinforceParams::Baseline::None;
  // Paper reward, reward-to-go: (0.6, 0.5, 0.2), scaled by one factor.
  auto adv = reinforce_advantages({{0.1f, 0.3f, 0.2f}}, 3, p);
  EXPECT_NEAR(adv[0] / adv[2], 3.0, 1e-5);
  EXPECT_NEAR(adv[1] / adv[2], 2.5, 1e-5);
  // Best so far: rises above the run's best (0.1, 0, 0.2) sum to its best gain, 0.3.
  p.reward = ReinforceParams::Reward::BestSoFar;
  adv = reinforce_advantages({{0.1f, 0.05f, 0.3f}}, 3, p);
  EXPECT_NEAR(adv[0] / adv[2], 1.5, 1e-5);
  EXPECT_NEAR(adv[1] / adv[2], 1.0, 1e-5);
}

class PolicyTraining : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = test::default_model();
    if (!model_) GTEST_SKIP() << "the default model (npm package) is not available here";
    visibility_ = default_visibility_model();
    SynthConfig c;
    c.occlusion_levels = {0.0f, 0.09f, 0.25f};
    for (int i = 0; i < 16; ++i) samples_.push_back(synthesize(*model_, "default", c, 5, i));
    for (const Sample& s : samples_)
      models_.emplace_back(*model_, model_->shape(s.truth->identity, s.truth->expression));
    for (size_t i = 0; i < samples_.size(); ++i)
      episodes_.push_back({samples_[i], models_[i], visibility_});
    protocol_.iterations = 1;
    protocol_.steps = 12;
    params_.batch = 4;
    params_.learning_rate = 3e-3f;
  }
  static PolicySet initial() {
    PolicySet set;
    set.sp_fps = default_sp_fps();
    for (uint64_t j = 0; j < set.sp_fps.size(); ++j)
      set.networks.push_back(PolicyNetworkWeights::initial({}, 11 + j));
    return set;
  }
  BatchReport sampled(const PolicySet& set) const {
    const PolicyFactory f = [&] {
      return std::make_unique<NetworkPolicy>(set, set.sp_fps, NetworkPolicy::Mode::Sample);
    };
    return evaluate_policy(f, episodes_, protocol_, 99, 2);
  }
  std::optional<FaceModel> model_;
  VisibilityModel visibility_;
  std::vector<Sample> samples_;
  std::vector<RegistrationModel> models_;
  std::vector<RegistrationInput> episodes_;
  RefinementParams protocol_;
  ReinforceParams params_;
};

TEST_F(PolicyTraining, ATrainingRunIncreasesTheMeanReward) {
  PolicyTrainer trainer(initial(), protocol_, params_);
  const double before = sampled(initial()).mean_reward;
  for (int e = 0; e < 6; ++e) trainer.train_epoch(episodes_);
  const double after = sampled(trainer.policies()).mean_reward;
  EXPECT_GT(after, before + 0.0001) << "before " << before << ", after " << after;
}

TEST_F(PolicyTraining, IsDeterministicForASeed) {
  PolicyTrainer a(initial(), protocol_, params_), b(initial(), protocol_, params_);
  const EpochReport ra = a.train_epoch(episodes_), rb = b.train_epoch(episodes_);
  EXPECT_EQ(ra.total.mean_reward, rb.total.mean_reward);
  EXPECT_EQ(a.policies().networks[2].flatten(), b.policies().networks[2].flatten());
  EXPECT_NE(a.policies().networks[2].flatten(), initial().networks[2].flatten());  // it learnt
}

TEST_F(PolicyTraining, ResumingFromACheckpointContinuesTheSameRun) {
  const std::string dir = (test::scratch_dir() / "checkpoint").string();
  PolicyTrainer straight(initial(), protocol_, params_);
  straight.train_epoch(episodes_);
  straight.save_checkpoint(dir);
  straight.train_epoch(episodes_);

  PolicyTrainer resumed(initial(), protocol_, params_);
  resumed.load_checkpoint(dir);
  EXPECT_EQ(resumed.epochs_done(), 1);
  resumed.train_epoch(episodes_);  // epoch 2: the same order, seeds and Adam moments
  EXPECT_EQ(resumed.policies().networks[0].flatten(), straight.policies().networks[0].flatten());
}

// Data parallel: 2 ranks, each rolling out half of every batch of 4, make the updates of one
// process on the same batches, up to the order of float additions: measured 1.9e-6 and 3.1e-6
// at most after an epoch of 4 updates, Adam's first steps dividing each gradient by its own
// size and so magnifying the last bits of small ones. Both ranks hold the same weights, bit
// for bit. With the
// look-ahead and entropy terms and the step-mean baseline too, whose normalisations are also
// the whole batch's.
TEST_F(PolicyTraining, TwoRanksMakeTheUpdatesOfOneProcessTo1e5) {
  ReinforceParams extras = params_;
  extras.lookahead = 0.5f, extras.entropy = 0.01f;
  extras.baseline = ReinforceParams::Baseline::StepMean;
  for (const ReinforceParams& params : {params_, extras}) {
    PolicyTrainer one(initial(), protocol_, params);
    const EpochReport alone = one.train_epoch(episodes_);
    std::vector<PolicySet> ranks(2);
    std::vector<EpochReport> reports(2);
    test::run_ranks(2, [&](const ProcessGroup& group) {
      ReinforceParams p = params;
      p.threads = 1;
      PolicyTrainer trainer(initial(), protocol_, p, &group);
      reports[group.rank()] = trainer.train_epoch(episodes_);
      ranks[group.rank()] = trainer.policies();
    });
    float worst = 0, moved = 0;
    for (size_t j = 0; j < ranks[0].networks.size(); ++j) {
      const std::vector<float> a = one.policies().networks[j].flatten(),
                               b = ranks[0].networks[j].flatten(),
                               start = initial().networks[j].flatten();
      ASSERT_EQ(b, ranks[1].networks[j].flatten()) << "rank 1's network " << j;
      for (size_t k = 0; k < a.size(); ++k)
        worst = std::max(worst, std::abs(a[k] - b[k])), moved = std::max(moved, std::abs(a[k] - start[k]));
    }
    EXPECT_LT(worst, 1e-5f);
    EXPECT_GT(moved, 1e-3f);  // it learnt: the comparison is not of untouched weights
    EXPECT_EQ(reports[0].total.episodes, alone.total.episodes);
    EXPECT_NEAR(reports[0].total.mean_reward, alone.total.mean_reward, 1e-9);
    EXPECT_NEAR(reports[1].total.mean_best, alone.total.mean_best, 1e-9);
    EXPECT_NEAR(reports[0].total.greedy_agreement, alone.total.greedy_agreement, 1e-9);
  }
}

// Ranks that resume from different checkpoints (no shared file system) would train different
// networks: the rank whose checkpoint is not rank 0's says so.
TEST_F(PolicyTraining, RanksWithDifferentCheckpointsAreRefused) {
  const auto root = test::scratch_dir();
  PolicyTrainer t(initial(), protocol_, params_);
  t.train_epoch(episodes_);
  t.save_checkpoint((root / "after1").string());
  t.train_epoch(episodes_);
  t.save_checkpoint((root / "after2").string());
  std::string error;
  test::run_ranks(2, [&](const ProcessGroup& group) {
    PolicyTrainer trainer(initial(), protocol_, params_, &group);
    const std::string dir = (root / (group.rank() == 0 ? "after1" : "after2")).string();
    if (group.rank() == 0) trainer.load_checkpoint(dir);
    else error = test::error_message([&] { trainer.load_checkpoint(dir); });
  });
  EXPECT_NE(error.find("rank 1 of 2: " + (root / "after2").string() +
                       " is after epoch 2, rank 0's after epoch 1: every rank must see the same "
                       "output folder"),
            std::string::npos)
      << error;
}

TEST_F(PolicyTraining, BadCheckpointsAndParametersAreRefused) {
  PolicyTrainer t(initial(), protocol_, params_);
  const auto dir = test::scratch_dir();
  EXPECT_NE(test::error_message([&] { t.load_checkpoint(dir.string()); })
                .find("no checkpoint to resume from"),
            std::string::npos);
  ReinforceParams bad = params_;
  bad.discount = 1.5f;
  EXPECT_NE(test::error_message([&] { PolicyTrainer(initial(), protocol_, bad); })
                .find("discount within [0, 1]"),
            std::string::npos);
}

}  // namespace
}  // namespace shr
