#include "data_parallel.h"

namespace shr::detail {

namespace {

// `tensors` (a gradient where `gradients`) as one buffer; an undefined one as zeros.
std::vector<float> flatten(const std::vector<torch::Tensor>& tensors, bool gradients) {
  std::vector<float> flat;
  for (const torch::Tensor& p : tensors) {
    const torch::Tensor t = gradients ? p.grad() : p.detach();
    if (!t.defined()) {
      flat.resize(flat.size() + p.numel(), 0.0f);
      continue;
    }
    const torch::Tensor c = t.to(torch::kFloat).contiguous();
    flat.insert(flat.end(), c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  }
  return flat;
}

void unflatten(const std::vector<float>& flat, const std::vector<torch::Tensor>& tensors) {
  torch::NoGradGuard no_grad;
  size_t offset = 0;
  for (torch::Tensor t : tensors) {
    t.copy_(torch::from_blob(const_cast<float*>(flat.data()) + offset, t.sizes(), torch::kFloat));
    offset += t.numel();
  }
}

}  // namespace

void take_rank0_values(const ProcessGroup& group, const std::vector<torch::Tensor>& tensors,
                       const char* what) {
  if (group.size() == 1) return;
  std::vector<float> flat = flatten(tensors, false);
  group.broadcast(flat.data(), flat.size(), what);
  unflatten(flat, tensors);
}

void sum_gradients(const ProcessGroup& group, const std::vector<torch::Tensor>& parameters) {
  if (group.size() == 1) return;
  // The gradients, then a flag per parameter: 1 on each rank that has its gradient.
  std::vector<float> flat = flatten(parameters, true);
  for (const torch::Tensor& p : parameters) flat.push_back(p.grad().defined() ? 1.0f : 0.0f);
  group.sum(flat.data(), flat.size(), "summing the gradients");
  size_t offset = 0;
  for (size_t k = 0; k < parameters.size(); ++k) {
    torch::Tensor p = parameters[k];
    const torch::Tensor sum =
        torch::from_blob(flat.data() + offset, p.sizes(), torch::kFloat).clone();
    offset += p.numel();
    if (flat[flat.size() - parameters.size() + k] == 0) continue;  // no rank's
    if (p.grad().defined()) p.mutable_grad().copy_(sum);
    else p.mutable_grad() = sum;
  }
}

void average(const ProcessGroup& group, const std::vector<torch::Tensor>& tensors, const char* what) {
  if (group.size() == 1) return;
  std::vector<float> flat = flatten(tensors, false);
  group.sum(flat.data(), flat.size(), what);
  for (float& v : flat) v /= static_cast<float>(group.size());
  unflatten(flat, tensors);
}

}  // namespace shr::detail
