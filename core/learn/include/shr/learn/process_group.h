// The processes of one data-parallel training run, on c10d's Gloo backend: the distributed
// runtime libtorch ships, the one PyTorch's DistributedDataParallel runs on.
//
// Ranks meet through a TCPStore that rank 0 serves at MASTER_ADDR:MASTER_PORT; every rank
// then holds the sum of what all ranks gave (sum) or rank 0's values (broadcast). A group of
// one process opens no socket and its operations do nothing. Every rank must call the same
// operations in the same order with the same sizes; an operation that fails (a process died:
// "Connection closed by peer", or did not answer within the timeout) throws
// std::runtime_error naming this rank and what it was doing.
// In shr_learn: it needs libtorch.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace shr {

struct ProcessGroupSettings {
  int rank = 0, world_size = 1;
  std::string master_addr = "127.0.0.1";
  int master_port = 29500;  // torchrun's default
  // How long a rank waits for the others, at the rendezvous and at each operation: longer than
  // the slowest rank's work between two operations (an epoch's checkpoint, its validation).
  double timeout_seconds = 600;
};

// From the environment torchrun sets (RANK, WORLD_SIZE, MASTER_ADDR, MASTER_PORT), or Slurm's
// srun (SLURM_PROCID, SLURM_NTASKS) where RANK and WORLD_SIZE are not set, and
// SHR_DIST_TIMEOUT (seconds). Unset: a group of one. Throws std::invalid_argument naming a
// variable that is malformed or out of range.
ProcessGroupSettings process_group_from_environment();

// Throws std::invalid_argument when rank, size, port or timeout are out of range.
void validate(const ProcessGroupSettings& settings);

class ProcessGroup {
 public:
  // A group of one.
  ProcessGroup();
  // `group`, or this process alone where it is null (what the trainers take).
  static const ProcessGroup& or_alone(const ProcessGroup* group);
  // Joins the run: blocks until every rank has (the timeout at most).
  explicit ProcessGroup(const ProcessGroupSettings& settings);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // Rank 0 alone writes checkpoints, logs and results, and prints progress.
  bool writes() const { return rank_ == 0; }
  // Whether this rank takes the k-th item of a batch: items go round the ranks.
  bool owns(size_t k) const { return static_cast<int>(k % size_) == rank_; }
  // "rank R of N" (for messages), empty in a group of one.
  std::string describe() const;

  // In place: every rank ends with the element-wise sum over the ranks. `what` names the
  // operation in an error ("summing the gradients").
  void sum(std::vector<double>& values, const char* what) const;
  void sum(float* values, size_t count, const char* what) const;
  // In place: every rank ends with rank 0's values.
  void broadcast(float* values, size_t count, const char* what) const;
  // Returns when every rank has called it.
  void barrier(const char* what) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int rank_ = 0, size_ = 1;
};

}  // namespace shr
