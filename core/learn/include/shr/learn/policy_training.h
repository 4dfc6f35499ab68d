// Training the policy networks with REINFORCE (Williams 1992; Section 3.4), in libtorch.
//
// An episode is one registration (Algorithm 1: T2 iterations, each SP moved T1 times) run
// with the networks sampling their actions; every run of one SP's T1 moves is one sequence
// for that SP's network, from a fresh LSTM state. The reward after move t of SP j is the
// paper's r^{j,t} = s^{j,t} - s^{j,0}; a move is credited with the discounted sum of the
// rewards from it to the end of its run (the reward-to-go: an action cannot change what came
// before it). A hypothesis that cannot be fitted gets r = -1 (scores lie in [0, 1]).
//
// Variance reduction (the paper names none; `baseline` chooses, and the closing note of the
// issue that added it shows what each does):
//   - StepMean: the return at step t minus the mean return at step t over the batch's runs of
//     the same SP;
//   - PreviousScore (the default): first, the return minus what it would be had the score
//     stayed at s^{j,t-1}, i.e. Σ_k γ^k (s^{j,t+k} - s^{j,t-1}): the discounted rise over the
//     score before the move. s^{j,t-1} is known before the action, so this baseline keeps the
//     gradient unbiased; it removes the part of the return that the run's earlier moves
//     earned. Then StepMean. (Paper reward only; with BestSoFar it is StepMean.)
// Advantages are divided by their standard deviation over the batch. Gradients are clipped
// by norm (the paper clips, with no value given) and applied with Adam.
//
// Rollouts run through the dependency-free networks (policy_network.h), on `threads` threads;
// the update replays the recorded states through the libtorch copies in one batched pass per
// SP. Same seed, data and thread count → same weights.
//
// Data parallel over a ProcessGroup (process_group.h), as PyTorch's DistributedDataParallel:
// `batch` is the whole group's. Every rank is given the same episodes; of each batch it rolls
// out the episodes it owns (the k-th goes to rank k mod N), each with the seed one process
// gives it. The baselines and the advantages' deviation are taken over the whole batch, the
// loss is the whole batch's mean, and the gradients are summed over the ranks: each rank makes
// the update one process makes on the same batch, up to the order of float additions.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "shr/learn/process_group.h"
#include "shr/registration/policy_network.h"
#include "shr/registration/refinement.h"

namespace shr {

struct ReinforceParams {
  // Paper: r^{j,t} = s^{j,t} - s^{j,0}. BestSoFar (an alternative, not the paper's): how far
  // s^{j,t} rises above the best score of the run so far (0 when it does not), so that a run's
  // rewards sum to what the protocol keeps, its best hypothesis's gain over the start.
  enum class Reward { Paper, BestSoFar };
  Reward reward = Reward::Paper;
  int batch = 8;                // episodes per update
  float learning_rate = 3e-3f;  // Adam
  float clip_norm = 1.0f;       // gradient norm per network
  float discount = 0.9f;        // of the reward-to-go within a run of T1 moves
  enum class Baseline { None, StepMean, PreviousScore };
  Baseline baseline = Baseline::PreviousScore;
  float entropy = 0.0f;         // weight of an entropy bonus (0: plain REINFORCE)
  // Weight of the look-ahead term (not the paper's; 0: off): training rollouts also score the
  // four moves of every step, as greedy does, and the loss adds -Σ_a π(a|τ) A(a), A being each
  // move's score minus the mean of the four: the exact expected one-step rise, no sampling
  // noise. Inference still sees τ alone and scores one hypothesis a move.
  float lookahead = 0.0f;
  uint64_t seed = 1;
  int threads = 2;
};

// What one update saw.
struct BatchReport {
  int episodes = 0, moves = 0;
  double mean_reward = 0;  // mean r^{j,t} over all moves
  double mean_gain = 0;    // mean of (best s - initial s) per episode
  double mean_best = 0;    // mean best s per episode (Fig. 6)
  double loss = 0;
  // With look-ahead: how often the networks' most likely action is greedy's (chance: 0.25).
  double greedy_agreement = -1;
};

struct EpochReport {
  int epoch = 0;  // 1-based
  BatchReport total;
  double seconds = 0;
};

class PolicyTrainer {
 public:
  // `initial` gives the SPs and the starting weights (rank 0's, in a group); `refinement` the
  // protocol of an episode. `group` (null: this process alone) outlives the trainer.
  PolicyTrainer(const PolicySet& initial, const RefinementParams& refinement,
                const ReinforceParams& params, const ProcessGroup* group = nullptr);
  ~PolicyTrainer();

  // Rollouts of the sampling policy on `episodes` (this rank's of them), then one REINFORCE
  // step per network. The report is the whole group's.
  BatchReport train_batch(const std::vector<RegistrationInput>& episodes, uint64_t seed);
  // One pass over `episodes` in an order shuffled by (seed, epoch), `batch` at a time.
  EpochReport train_epoch(const std::vector<RegistrationInput>& episodes,
                          const std::function<void(const BatchReport&, int done)>& on_batch = {});

  // The current weights, with `provenance` (JSON object text) recorded.
  PolicySet policies(const std::string& provenance = "{}") const;
  int epochs_done() const { return epochs_done_; }

  // Writes DIR/policy.json (+ .npy), DIR/optimizer.pt and DIR/state.json.
  void save_checkpoint(const std::string& dir) const;
  // Restores a checkpoint written by save_checkpoint; throws std::runtime_error naming the file,
  // or, in a group, when the ranks' checkpoints are of different epochs.
  void load_checkpoint(const std::string& dir);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int epochs_done_ = 0;
};

// A fresh policy per episode (policies keep per-run state).
using PolicyFactory = std::function<std::unique_ptr<Policy>()>;

// What training reports, without training: registrations of `episodes` with a policy, on
// `threads` threads; in a group, each rank registers the episodes it owns and the report is
// the whole group's.
BatchReport evaluate_policy(const PolicyFactory& make_policy,
                            const std::vector<RegistrationInput>& episodes,
                            const RefinementParams& refinement, uint64_t seed, int threads,
                            const ProcessGroup* group = nullptr);

// The advantage of each move of a batch of runs of one SP, from each run's rewards
// r^{j,t} (runs x `steps`): the credit assignment described at the top, [t * runs + run]. In
// a group, `rewards` are this rank's runs and the baseline and deviation the whole batch's.
std::vector<double> reinforce_advantages(const std::vector<std::vector<float>>& rewards, int steps,
                                         const ReinforceParams& params,
                                         const ProcessGroup* group = nullptr);

// The libtorch network's action probabilities over one run of states (from a fresh LSTM
// state): what training differentiates, for checking the dependency-free path against.
std::vector<std::array<float, kNumActions>> torch_policy_probabilities(
    const PolicyNetworkWeights& weights, const std::vector<Eigen::VectorXf>& states);

}  // namespace shr
