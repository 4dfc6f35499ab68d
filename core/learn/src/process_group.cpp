#include "shr/learn/process_group.h"

#include <torch/torch.h>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <chrono>
#include <cstdlib>
#include <stdexcept>

namespace shr {

namespace {

// The variable's value as an integer in [lo, hi]; `fallback` when it is unset or empty.
long env_integer(const char* name, long fallback, long lo, long hi) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (*end != '\0' || n < lo || n > hi)
    throw std::invalid_argument(std::string(name) + "='" + v + "': not an integer in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return n;
}

bool is_loopback(const std::string& addr) {
  return addr == "localhost" || addr.rfind("127.", 0) == 0 || addr == "::1";
}

// The interface Gloo's connections use: GLOO_SOCKET_IFNAME's (PyTorch's variable) when set;
// the loopback for a run on one machine; else the address this host's name resolves to.
std::shared_ptr<gloo::transport::Device> gloo_device(const ProcessGroupSettings& s) {
  if (const char* ifname = std::getenv("GLOO_SOCKET_IFNAME"); ifname && *ifname)
    return c10d::ProcessGroupGloo::createDeviceForInterface(ifname);
  if (is_loopback(s.master_addr)) return c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1");
  return c10d::ProcessGroupGloo::createDefaultDevice();
}

}  // namespace

ProcessGroupSettings process_group_from_environment() {
  ProcessGroupSettings s;
  const bool torchrun = std::getenv("WORLD_SIZE") != nullptr;
  const char* const rank = torchrun ? "RANK" : "SLURM_PROCID";
  const char* const size = torchrun ? "WORLD_SIZE" : "SLURM_NTASKS";
  s.world_size = static_cast<int>(env_integer(size, 1, 1, 65536));
  s.rank = static_cast<int>(env_integer(rank, 0, 0, s.world_size - 1));
  if (const char* addr = std::getenv("MASTER_ADDR"); addr && *addr) s.master_addr = addr;
  s.master_port = static_cast<int>(env_integer("MASTER_PORT", s.master_port, 1, 65535));
  s.timeout_seconds =
      static_cast<double>(env_integer("SHR_DIST_TIMEOUT", static_cast<long>(s.timeout_seconds), 1, 86400));
  return s;
}

void validate(const ProcessGroupSettings& s) {
  if (s.world_size < 1 || s.rank < 0 || s.rank >= s.world_size)
    throw std::invalid_argument("rank " + std::to_string(s.rank) + " of " +
                                std::to_string(s.world_size) +
                                " processes: the ranks of N processes are 0 to N-1");
  if (s.master_port < 1 || s.master_port > 65535)
    throw std::invalid_argument("master port " + std::to_string(s.master_port) + ": not in [1, 65535]");
  if (!(s.timeout_seconds > 0))
    throw std::invalid_argument("the distributed timeout must be positive");
  if (s.world_size > 1 && s.master_addr.empty())
    throw std::invalid_argument("a run of several processes needs the master's address (MASTER_ADDR)");
}

struct ProcessGroup::Impl {
  c10::intrusive_ptr<c10d::ProcessGroupGloo> gloo;
};

ProcessGroup::ProcessGroup() = default;

const ProcessGroup& ProcessGroup::or_alone(const ProcessGroup* group) {
  static const ProcessGroup alone;
  return group ? *group : alone;
}

ProcessGroup::ProcessGroup(const ProcessGroupSettings& s) : rank_(s.rank), size_(s.world_size) {
  validate(s);
  if (size_ == 1) return;
  const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(s.timeout_seconds * 1000));
  const std::string where = s.master_addr + ":" + std::to_string(s.master_port);
  try {
    c10d::TCPStoreOptions store_options;
    store_options.port = static_cast<uint16_t>(s.master_port);
    store_options.isServer = rank_ == 0;
    store_options.numWorkers = size_;
    store_options.timeout = timeout;
    auto store = c10::make_intrusive<c10d::TCPStore>(s.master_addr, store_options);
    auto options = c10d::ProcessGroupGloo::Options::create(timeout);
    options->devices.push_back(gloo_device(s));
    options->threads = 1;  // the operations are small and few: one per batch
    impl_ = std::make_unique<Impl>();
    impl_->gloo = c10::make_intrusive<c10d::ProcessGroupGloo>(store, rank_, size_, options);
  } catch (const std::exception& e) {
    const std::string why = e.what();
    throw std::runtime_error(
        describe() + ": cannot join the run at " + where + " within " +
        std::to_string(static_cast<int>(s.timeout_seconds)) + " s (" +
        why.substr(0, why.find('\n')) +
        "): every rank must start, with the same MASTER_ADDR, MASTER_PORT and WORLD_SIZE, and "
        "rank 0's port must be free");
  }
}

ProcessGroup::~ProcessGroup() = default;

std::string ProcessGroup::describe() const {
  return size_ == 1 ? "" : "rank " + std::to_string(rank_) + " of " + std::to_string(size_);
}

namespace {

// Runs a collective operation; a failure becomes an error naming the rank and the operation.
void run(const ProcessGroup& group, const char* what,
         const std::function<c10::intrusive_ptr<c10d::Work>()>& operation) {
  try {
    operation()->wait();
  } catch (const std::exception& e) {
    const std::string why = e.what();
    throw std::runtime_error(group.describe() + ": " + what + " failed (" +
                             why.substr(0, why.find('\n')) +
                             "): another process of the run stopped or stopped answering (its "
                             "own output says why); --resume continues from the last checkpoint");
  }
}

}  // namespace

void ProcessGroup::sum(std::vector<double>& values, const char* what) const {
  if (size_ == 1 || values.empty()) return;
  std::vector<at::Tensor> t{torch::from_blob(values.data(), {static_cast<int64_t>(values.size())},
                                             torch::kDouble)};
  run(*this, what, [&] { return impl_->gloo->allreduce(t); });
}

void ProcessGroup::sum(float* values, size_t count, const char* what) const {
  if (size_ == 1 || count == 0) return;
  std::vector<at::Tensor> t{torch::from_blob(values, {static_cast<int64_t>(count)}, torch::kFloat)};
  run(*this, what, [&] { return impl_->gloo->allreduce(t); });
}

void ProcessGroup::broadcast(float* values, size_t count, const char* what) const {
  if (size_ == 1 || count == 0) return;
  std::vector<at::Tensor> t{torch::from_blob(values, {static_cast<int64_t>(count)}, torch::kFloat)};
  run(*this, what, [&] { return impl_->gloo->broadcast(t); });
}

void ProcessGroup::barrier(const char* what) const {
  if (size_ == 1) return;
  run(*this, what, [&] { return impl_->gloo->barrier(); });
}

}  // namespace shr
