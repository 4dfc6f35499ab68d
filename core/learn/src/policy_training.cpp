#include "shr/learn/policy_training.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>

#include "data_parallel.h"
#include "shr/common/atomic_file.h"
#include "shr/common/json_file.h"
#include "shr/common/parallel.h"

namespace shr {

namespace {

namespace fs = std::filesystem;

// The network of policy_network.h in libtorch, over whole sequences: [T, B, input] → logits
// [T, B, 4]. Parameter names match the file's tensor names.
struct TorchPolicyImpl : torch::nn::Module {
  explicit TorchPolicyImpl(const PolicyArchitecture& a) : slope(a.leaky_slope) {
    for (int l = 0; l < a.fc_layers; ++l) {
      fc.push_back(register_module("fc" + std::to_string(l),
                                   torch::nn::Linear(l == 0 ? a.input : a.hidden, a.hidden)));
    }
    lstm = register_module("lstm", torch::nn::LSTM(torch::nn::LSTMOptions(a.hidden, a.hidden)));
    out = register_module("out", torch::nn::Linear(a.hidden, kNumActions));
  }
  torch::Tensor forward(torch::Tensor x) {
    for (auto& layer : fc) x = torch::leaky_relu(layer->forward(x), slope);
    return out->forward(std::get<0>(lstm->forward(x)));
  }
  double slope;
  std::vector<torch::nn::Linear> fc;
  torch::nn::LSTM lstm{nullptr};
  torch::nn::Linear out{nullptr};
};
TORCH_MODULE(TorchPolicy);

void copy_into(TorchPolicy& net, const PolicyNetworkWeights& w) {
  torch::NoGradGuard no_grad;
  std::vector<float> flat = w.flatten();
  auto params = net->named_parameters();
  size_t offset = 0;
  for (const auto& [name, shape] : w.tensor_shapes()) {
    const std::vector<int64_t> dims(shape.begin(), shape.end());
    params[name].copy_(torch::from_blob(flat.data() + offset, dims, torch::kFloat));
    offset += std::accumulate(dims.begin(), dims.end(), size_t{1}, std::multiplies<>());
  }
}

PolicyNetworkWeights copy_out(const TorchPolicy& net, const PolicyNetworkWeights& like) {
  std::vector<float> flat;
  flat.reserve(like.parameter_count());
  const auto params = net->named_parameters();
  for (const auto& [name, shape] : like.tensor_shapes()) {
    const torch::Tensor t = params[name].detach().contiguous();
    flat.insert(flat.end(), t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
  }
  return PolicyNetworkWeights::unflatten(like.arch, flat.data());
}

uint64_t mix(uint64_t a, uint64_t b) {  // SplitMix64 of a combination: independent streams
  uint64_t z = a * 0x9E3779B97F4A7C15ull + b + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

float reward_of(const Move& m) { return std::isfinite(m.reward) ? m.reward : -1.0f; }

// Samples actions from the networks like NetworkPolicy, and also scores all four moves of
// every step (what greedy looks at) for the look-ahead term of training.
class LookaheadPolicy : public Policy {
 public:
  LookaheadPolicy(const PolicySet& set, const std::vector<int>& sp_fps)
      : net_(set, sp_fps, NetworkPolicy::Mode::Sample) {}
  std::string name() const override { return "network"; }
  void begin(int sp) override { net_.begin(sp); }
  PolicyDecision decide(const PolicyInput& input, std::mt19937_64& rng) override {
    std::array<float, kNumActions> s{};
    for (int a = 0; a < kNumActions; ++a) s[a] = input.score_after(static_cast<Action>(a));
    lookahead.push_back(s);
    return net_.decide(input, rng);
  }
  std::vector<std::array<float, kNumActions>> lookahead;  // per move, in trace order

 private:
  NetworkPolicy net_;
};

struct Rollout {
  std::vector<std::optional<Trace>> traces;
  std::vector<std::unique_ptr<Policy>> policies;  // as they ended each episode
};

// One registration per episode this rank owns; an episode that cannot be registered at all,
// or that another rank owns, has no trace.
Rollout rollout(const PolicyFactory& make_policy, const std::vector<RegistrationInput>& episodes,
                const RefinementParams& refinement, uint64_t seed, int threads,
                const ProcessGroup& group) {
  Rollout r;
  r.traces.resize(episodes.size());
  r.policies.resize(episodes.size());
  std::vector<int> mine;
  for (size_t i = 0; i < episodes.size(); ++i)
    if (group.owns(i)) mine.push_back(static_cast<int>(i));
  parallel_for(static_cast<int>(mine.size()), threads, [&](int k) {
    const int i = mine[k];
    r.policies[i] = make_policy();
    RefinementParams p = refinement;
    p.seed = mix(seed, static_cast<uint64_t>(i));
    try {
      r.traces[i] = refine(episodes[i], *r.policies[i], p);
    } catch (const std::invalid_argument&) {
      r.traces[i].reset();
    }
  });
  return r;
}

// How often the networks' most likely action is the one greedy would take (the best of the
// four look-ahead scores): {agreements, moves looked ahead}.
std::array<double, 2> greedy_agreements(const Rollout& r) {
  std::array<double, 2> counts{};
  for (size_t e = 0; e < r.traces.size(); ++e) {
    const auto* la = dynamic_cast<const LookaheadPolicy*>(r.policies[e].get());
    if (!r.traces[e] || !la || la->lookahead.size() != r.traces[e]->moves.size()) continue;
    for (size_t k = 0; k < la->lookahead.size(); ++k) {
      const auto& p = r.traces[e]->moves[k].probabilities;
      const auto& s = la->lookahead[k];
      counts[0] += std::max_element(p.begin(), p.end()) - p.begin() ==
                   std::max_element(s.begin(), s.end()) - s.begin();
      ++counts[1];
    }
  }
  return counts;
}

// The group's report of a rollout; agreement -1 without look-ahead.
BatchReport summarise(const Rollout& rollout, const ProcessGroup& group) {
  // episodes, moves, Σ reward, Σ gain, Σ best s, agreements, moves looked ahead
  std::vector<double> sums(7, 0.0);
  for (const auto& t : rollout.traces) {
    if (!t) continue;
    ++sums[0];
    for (const Move& m : t->moves) sums[2] += reward_of(m), ++sums[1];
    if (t->initial.valid) sums[3] += t->best.score.s - t->initial.score.s;
    sums[4] += t->best.score.s;
  }
  const std::array<double, 2> agreements = greedy_agreements(rollout);
  sums[5] = agreements[0], sums[6] = agreements[1];
  group.sum(sums, "summing the batch's rewards");
  BatchReport r;
  r.episodes = static_cast<int>(sums[0]), r.moves = static_cast<int>(sums[1]);
  r.mean_reward = r.moves ? sums[2] / r.moves : 0;
  r.mean_gain = r.episodes ? sums[3] / r.episodes : 0;
  r.mean_best = r.episodes ? sums[4] / r.episodes : 0;
  r.greedy_agreement = sums[6] > 0 ? sums[5] / sums[6] : -1;
  return r;
}

void add(BatchReport& total, const BatchReport& b) {
  const double moves = total.moves + b.moves, episodes = total.episodes + b.episodes;
  if (moves > 0)
    total.mean_reward = (total.mean_reward * total.moves + b.mean_reward * b.moves) / moves;
  if (episodes > 0) {
    total.mean_gain = (total.mean_gain * total.episodes + b.mean_gain * b.episodes) / episodes;
    total.mean_best = (total.mean_best * total.episodes + b.mean_best * b.episodes) / episodes;
    total.loss = (total.loss * total.episodes + b.loss * b.episodes) / episodes;
    total.greedy_agreement =
        (total.greedy_agreement * total.episodes + b.greedy_agreement * b.episodes) / episodes;
  }
  total.moves += b.moves, total.episodes += b.episodes;
}

// This rank's runs of one SP in a batch, as the tensors of one sequence batch.
struct RunBatch {
  int steps = 0, runs = 0;
  double group_runs = 0;  // the whole group's
  std::vector<float> states;    // [T, R, input]
  std::vector<int64_t> actions;  // [T, R]
  std::vector<float> advantages;  // [T, R]
  std::vector<float> lookahead;   // [T, R, 4]: each action's rise over the mean of the four
};

// The four look-ahead scores as advantages: each minus their mean; a move that cannot be
// fitted counts as 0.05 below the worst that can.
std::array<float, kNumActions> lookahead_advantage(std::array<float, kNumActions> s) {
  float worst = std::numeric_limits<float>::infinity();
  for (float v : s) if (std::isfinite(v)) worst = std::min(worst, v);
  if (!std::isfinite(worst)) return {};
  float mean = 0;
  for (float& v : s) mean += (v = std::isfinite(v) ? v : worst - 0.05f);
  mean /= kNumActions;
  for (float& v : s) v -= mean;
  return s;
}

RunBatch gather_runs(const Rollout& rollout, int sp, int steps, int input,
                     const ReinforceParams& p, const ProcessGroup& group) {
  std::vector<const Move*> firsts;  // the first move of each run of this SP
  std::vector<const std::array<float, kNumActions>*> looks;  // its look-ahead, if recorded
  for (size_t e = 0; e < rollout.traces.size(); ++e) {
    const auto& t = rollout.traces[e];
    if (!t) continue;
    const auto* la = dynamic_cast<const LookaheadPolicy*>(rollout.policies[e].get());
    for (size_t k = 0; k + steps <= t->moves.size(); k += steps) {
      if (t->moves[k].sp != sp) continue;
      firsts.push_back(&t->moves[k]);
      looks.push_back(la && la->lookahead.size() == t->moves.size() ? &la->lookahead[k] : nullptr);
    }
  }
  RunBatch b;
  b.steps = steps, b.runs = static_cast<int>(firsts.size());
  const size_t tr = static_cast<size_t>(steps) * b.runs;
  b.states.resize(tr * input);
  b.actions.resize(tr);
  std::vector<std::vector<float>> rewards(b.runs, std::vector<float>(steps));
  if (p.lookahead > 0) b.lookahead.assign(tr * kNumActions, 0.0f);
  double sq = 0;
  for (int r = 0; r < b.runs; ++r) {
    for (int t = 0; t < steps; ++t) {
      const Move& m = firsts[r][t];
      const size_t at = static_cast<size_t>(t) * b.runs + r;
      rewards[r][t] = reward_of(m);
      if (p.lookahead > 0 && looks[r]) {
        const auto a = lookahead_advantage(looks[r][t]);
        for (int k = 0; k < kNumActions; ++k) sq += a[k] * a[k];
        std::copy(a.begin(), a.end(), b.lookahead.begin() + at * kNumActions);
      }
      b.actions[at] = static_cast<int>(m.action);
      std::copy(m.state.data(), m.state.data() + input, b.states.begin() + at * input);
    }
  }
  const std::vector<double> adv = reinforce_advantages(rewards, steps, p, &group);
  b.advantages.assign(adv.begin(), adv.end());
  std::vector<double> totals{static_cast<double>(b.runs), sq, static_cast<double>(b.lookahead.size())};
  group.sum(totals, "summing the look-ahead advantages");
  b.group_runs = totals[0];
  const float scale = static_cast<float>(1.0 / (std::sqrt(totals[1] / std::max(1.0, totals[2])) + 1e-8));
  for (float& v : b.lookahead) v *= scale;
  return b;
}

}  // namespace

std::vector<double> reinforce_advantages(const std::vector<std::vector<float>>& rewards, int steps,
                                         const ReinforceParams& p, const ProcessGroup* in) {
  const ProcessGroup& group = ProcessGroup::or_alone(in);
  const int runs = static_cast<int>(rewards.size());
  std::vector<double> adv(static_cast<size_t>(steps) * runs);
  for (int r = 0; r < runs; ++r) {
    if (static_cast<int>(rewards[r].size()) != steps)
      throw std::invalid_argument("reinforce: every run needs as many rewards");
    std::vector<float> reward(steps);
    float best = 0;  // the run's best r so far (r = 0 at its start)
    for (int t = 0; t < steps; ++t) {
      const float rt = rewards[r][t];
      reward[t] = p.reward == ReinforceParams::Reward::Paper ? rt : std::max(0.0f, rt - best);
      best = std::max(best, rt);
    }
    const bool previous = p.baseline == ReinforceParams::Baseline::PreviousScore &&
                          p.reward == ReinforceParams::Reward::Paper;
    double g = 0, weight = 0;  // weight: Σ_k γ^k over the rewards in g
    for (int t = steps - 1; t >= 0; --t) {
      g = reward[t] + p.discount * g;
      weight = 1 + p.discount * weight;
      adv[static_cast<size_t>(t) * runs + r] =
          previous && t > 0 ? g - weight * rewards[r][t - 1] : g;
    }
  }
  // The group's sums: per step, of the advantages (for the baseline), then the run count.
  std::vector<double> sums(steps + 1, 0.0);
  for (int t = 0; t < steps; ++t)
    for (int r = 0; r < runs; ++r) sums[t] += adv[t * runs + r];
  sums[steps] = runs;
  group.sum(sums, "summing the advantages");
  const double group_runs = sums[steps];
  if (p.baseline != ReinforceParams::Baseline::None && group_runs > 0) {
    for (int t = 0; t < steps; ++t) {
      const double mean = sums[t] / group_runs;
      for (int r = 0; r < runs; ++r) adv[t * runs + r] -= mean;
    }
  }
  std::vector<double> sq{0.0};
  for (double a : adv) sq[0] += a * a;
  group.sum(sq, "summing the advantages' squares");
  const double scale = 1.0 / (std::sqrt(sq[0] / std::max(1.0, steps * group_runs)) + 1e-8);
  for (double& a : adv) a *= scale;
  return adv;
}

struct PolicyTrainer::Impl {
  PolicySet set;
  RefinementParams refinement;
  ReinforceParams params;
  const ProcessGroup* group = nullptr;
  std::vector<TorchPolicy> nets;
  std::unique_ptr<torch::optim::Adam> optimizer;

  std::vector<torch::Tensor> parameters() const {
    std::vector<torch::Tensor> all;
    for (const TorchPolicy& net : nets)
      for (const torch::Tensor& t : net->parameters()) all.push_back(t);
    return all;
  }
  // Every rank starts from rank 0's weights, as DistributedDataParallel does.
  void take_rank0_weights() {
    if (group->size() == 1) return;
    detail::take_rank0_values(*group, parameters(), "taking rank 0's initial weights");
    for (size_t j = 0; j < nets.size(); ++j) set.networks[j] = copy_out(nets[j], set.networks[j]);
  }
};

PolicyTrainer::PolicyTrainer(const PolicySet& initial, const RefinementParams& refinement,
                             const ReinforceParams& params, const ProcessGroup* group)
    : impl_(std::make_unique<Impl>()) {
  if (initial.networks.size() != initial.sp_fps.size() || initial.networks.empty())
    throw std::invalid_argument("policy training: one network per SP is needed");
  if (params.batch < 1 || !(params.learning_rate > 0) || !(params.clip_norm > 0) ||
      !(params.discount >= 0 && params.discount <= 1) || params.threads < 1)
    throw std::invalid_argument(
        "policy training: batch, learning rate, clip norm and threads must be positive and the "
        "discount within [0, 1]");
  // Each episode's SPs must have networks (NetworkPolicy checks it on the first rollout).
  impl_->set = initial;
  impl_->refinement = refinement;
  impl_->params = params;
  impl_->group = &ProcessGroup::or_alone(group);
  torch::set_num_threads(params.threads);
  for (const PolicyNetworkWeights& w : initial.networks) {
    impl_->nets.emplace_back(w.arch);
    copy_into(impl_->nets.back(), w);
  }
  impl_->take_rank0_weights();
  impl_->optimizer = std::make_unique<torch::optim::Adam>(
      impl_->parameters(), torch::optim::AdamOptions(params.learning_rate));
}

PolicyTrainer::~PolicyTrainer() = default;

BatchReport PolicyTrainer::train_batch(const std::vector<RegistrationInput>& episodes,
                                       uint64_t seed) {
  Impl& m = *impl_;
  const PolicySet& set = m.set;
  const PolicyFactory sampling = [&]() -> std::unique_ptr<Policy> {
    if (m.params.lookahead > 0) return std::make_unique<LookaheadPolicy>(set, m.refinement.sp_fps);
    return std::make_unique<NetworkPolicy>(set, m.refinement.sp_fps, NetworkPolicy::Mode::Sample);
  };
  const Rollout episodes_run =
      rollout(sampling, episodes, m.refinement, seed, m.params.threads, *m.group);
  BatchReport report = summarise(episodes_run, *m.group);
  if (report.episodes == 0) return report;

  m.optimizer->zero_grad();
  torch::Tensor loss = torch::zeros({});
  for (size_t j = 0; j < m.nets.size(); ++j) {
    const int input = m.set.networks[j].arch.input;
    RunBatch b = gather_runs(episodes_run, static_cast<int>(j), m.refinement.steps, input,
                             m.params, *m.group);
    if (b.runs == 0) continue;
    // Means over the whole batch's moves, of which this rank has some: the ranks' losses sum
    // to the batch's.
    const double moves = b.steps * b.group_runs;
    // Cloned: backward() reads them after `b` is gone.
    const torch::Tensor states =
        torch::from_blob(b.states.data(), {b.steps, b.runs, input}, torch::kFloat).clone();
    const torch::Tensor actions =
        torch::from_blob(b.actions.data(), {b.steps, b.runs, 1}, torch::kLong).clone();
    const torch::Tensor adv =
        torch::from_blob(b.advantages.data(), {b.steps, b.runs}, torch::kFloat).clone();
    const torch::Tensor logp = torch::log_softmax(m.nets[j]->forward(states), 2);
    const torch::Tensor chosen = logp.gather(2, actions).squeeze(2);
    torch::Tensor l = -(chosen * adv).sum() / moves;
    if (m.params.entropy > 0) l = l + m.params.entropy * (logp.exp() * logp).sum() / moves;
    if (m.params.lookahead > 0) {
      const torch::Tensor look =
          torch::from_blob(b.lookahead.data(), {b.steps, b.runs, kNumActions}, torch::kFloat)
              .clone();
      l = l - m.params.lookahead * (logp.exp() * look).sum() / moves;
    }
    loss = loss + l;
  }
  if (loss.requires_grad()) loss.backward();  // not on a rank that had no run this batch
  detail::sum_gradients(*m.group, m.parameters());
  for (TorchPolicy& net : m.nets)
    torch::nn::utils::clip_grad_norm_(net->parameters(), m.params.clip_norm);
  m.optimizer->step();
  for (size_t j = 0; j < m.nets.size(); ++j)
    m.set.networks[j] = copy_out(m.nets[j], m.set.networks[j]);
  std::vector<double> total_loss{loss.item<double>()};
  m.group->sum(total_loss, "summing the loss");
  report.loss = total_loss[0];
  return report;
}

EpochReport PolicyTrainer::train_epoch(
    const std::vector<RegistrationInput>& episodes,
    const std::function<void(const BatchReport&, int done)>& on_batch) {
  const auto start = std::chrono::steady_clock::now();
  EpochReport report;
  report.epoch = epochs_done_ + 1;
  std::vector<size_t> order(episodes.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 shuffle(mix(impl_->params.seed, static_cast<uint64_t>(report.epoch)));
  std::shuffle(order.begin(), order.end(), shuffle);
  const size_t batch = static_cast<size_t>(impl_->params.batch);
  for (size_t first = 0; first < order.size(); first += batch) {
    std::vector<RegistrationInput> chunk;
    for (size_t k = first; k < std::min(order.size(), first + batch); ++k)
      chunk.push_back(episodes[order[k]]);
    const uint64_t seed = mix(mix(impl_->params.seed, report.epoch), first);
    const BatchReport b = train_batch(chunk, seed);
    add(report.total, b);
    if (on_batch) on_batch(b, static_cast<int>(first + chunk.size()));
  }
  ++epochs_done_;
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

PolicySet PolicyTrainer::policies(const std::string& provenance) const {
  PolicySet s = impl_->set;
  s.provenance = provenance;
  return s;
}

void PolicyTrainer::save_checkpoint(const std::string& dir) const {
  write_folder_atomically(dir, [&](const std::string& staging) {
    save_policy_set((fs::path(staging) / "policy.json").string(), policies());
    torch::save(*impl_->optimizer, (fs::path(staging) / "optimizer.pt").string());
    const nlohmann::json state = {{"format", "shr-policy-checkpoint"},
                                  {"version", 1},
                                  {"epochs_done", epochs_done_},
                                  {"seed", impl_->params.seed}};
    write_json_file((fs::path(staging) / "state.json").string(), state, 1);
  });
}

void PolicyTrainer::load_checkpoint(const std::string& dir) {
  const std::string state_path = (fs::path(dir) / "state.json").string();
  if (!fs::is_regular_file(state_path))
    throw std::runtime_error(state_path + ": no checkpoint to resume from");
  const JsonDocument state = read_json_file(state_path, "the checkpoint");
  check_format(state.root(), "shr-policy-checkpoint", 1);
  const int epochs = state.root().at("epochs_done").integer();
  const PolicySet set = load_policy_set((fs::path(dir) / "policy.json").string());
  if (set.sp_fps != impl_->set.sp_fps || set.networks.front().parameter_count() !=
                                             impl_->set.networks.front().parameter_count())
    throw std::runtime_error(dir + ": the checkpoint's SPs or architecture differ from this run's");
  for (size_t j = 0; j < impl_->nets.size(); ++j) copy_into(impl_->nets[j], set.networks[j]);
  impl_->set.networks = set.networks;
  const std::string opt = (fs::path(dir) / "optimizer.pt").string();
  try {
    torch::load(*impl_->optimizer, opt);
  } catch (const c10::Error& e) {
    throw std::runtime_error(opt + ": cannot read the optimiser state (" + e.what_without_backtrace() +
                             ")");
  }
  // Ranks that read different checkpoints would train different networks.
  float first = static_cast<float>(epochs);
  impl_->group->broadcast(&first, 1, "comparing the ranks' checkpoints");
  if (first != static_cast<float>(epochs))
    throw std::runtime_error(impl_->group->describe() + ": " + dir + " is after epoch " +
                             std::to_string(epochs) + ", rank 0's after epoch " +
                             std::to_string(static_cast<int>(first)) +
                             ": every rank must see the same output folder (a shared file system)");
  epochs_done_ = epochs;
}

std::vector<std::array<float, kNumActions>> torch_policy_probabilities(
    const PolicyNetworkWeights& weights, const std::vector<Eigen::VectorXf>& states) {
  TorchPolicy net(weights.arch);
  copy_into(net, weights);
  const int64_t t = static_cast<int64_t>(states.size()), n = weights.arch.input;
  torch::Tensor x = torch::empty({t, 1, n});
  for (int64_t k = 0; k < t; ++k) {
    if (states[k].size() != n) throw std::invalid_argument("torch policy: wrong state size");
    std::copy(states[k].data(), states[k].data() + n, x[k][0].data_ptr<float>());
  }
  torch::NoGradGuard no_grad;
  const torch::Tensor p = torch::softmax(net->forward(x), 2).contiguous();
  std::vector<std::array<float, kNumActions>> out(states.size());
  for (int64_t k = 0; k < t; ++k)
    std::copy_n(p[k][0].data_ptr<float>(), kNumActions, out[k].begin());
  return out;
}

BatchReport evaluate_policy(const PolicyFactory& make_policy,
                            const std::vector<RegistrationInput>& episodes,
                            const RefinementParams& refinement, uint64_t seed, int threads,
                            const ProcessGroup* group) {
  const ProcessGroup& g = ProcessGroup::or_alone(group);
  return summarise(rollout(make_policy, episodes, refinement, seed, threads, g), g);
}

}  // namespace shr
