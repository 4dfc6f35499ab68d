// What data-parallel training does to a network's tensors across a ProcessGroup
// (process_group.h), as PyTorch's DistributedDataParallel does. Each is one collective
// operation over all the tensors; in a group of one, nothing.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "shr/learn/process_group.h"

namespace shr::detail {

// Every rank ends with rank 0's values (the weights a run starts from).
void take_rank0_values(const ProcessGroup& group, const std::vector<torch::Tensor>& tensors,
                       const char* what);

// Every rank ends with the sum of the ranks' gradients of `parameters`, each rank's being of
// its part of the batch's loss. A parameter no rank has a gradient for keeps none (the
// optimiser leaves it alone, as it would in one process).
void sum_gradients(const ProcessGroup& group, const std::vector<torch::Tensor>& parameters);

// Every rank ends with the mean over the ranks (batch normalisation's running statistics).
void average(const ProcessGroup& group, const std::vector<torch::Tensor>& tensors, const char* what);

}  // namespace shr::detail
