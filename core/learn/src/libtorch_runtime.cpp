#include "shr/learn/libtorch_runtime.h"

#include <ATen/Parallel.h>
#include <torch/script.h>
#include <torch/version.h>

#include <algorithm>

#include "shr/common/plugin.h"

namespace shr {

namespace {

FloatTensor to_float_tensor(const torch::Tensor& t) {
  const torch::Tensor c = t.to(torch::kFloat32).contiguous();
  FloatTensor out{std::vector<int64_t>(c.sizes().begin(), c.sizes().end()), {}};
  out.values.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  return out;
}

class LibtorchModule final : public ScriptModule {
 public:
  explicit LibtorchModule(torch::jit::script::Module module) : module_(std::move(module)) { module_.eval(); }

  std::vector<std::optional<FloatTensor>> forward(const FloatTensor& input) const override {
    try {
      const torch::NoGradGuard no_grad;
      // from_blob does not copy; forward does not write to its input.
      const torch::Tensor x = torch::from_blob(const_cast<float*>(input.values.data()), input.shape, torch::kFloat32);
      const torch::jit::IValue out = module_.forward({x});
      std::vector<std::optional<FloatTensor>> outputs;
      if (out.isTensor()) outputs.emplace_back(to_float_tensor(out.toTensor()));
      if (out.isTuple())
        for (const torch::jit::IValue& e : out.toTuple()->elements())
          outputs.push_back(e.isTensor() ? std::optional(to_float_tensor(e.toTensor())) : std::nullopt);
      return outputs;
    } catch (const c10::Error& e) {
      throw std::runtime_error(e.what_without_backtrace());
    }
  }

 private:
  mutable torch::jit::script::Module module_;  // forward is not const in libtorch
};

class Libtorch final : public TorchRuntime {
 public:
  std::unique_ptr<ScriptModule> load(const std::string& path) const override {
    try {
      return std::make_unique<LibtorchModule>(torch::jit::load(path));
    } catch (const c10::Error& e) {
      throw std::runtime_error(e.what_without_backtrace());
    }
  }
  void set_threads(int threads) const override { at::set_num_threads(std::max(1, threads)); }
  std::string blas() const override {
    for (const char* name : {"libopenblas", "libmkl", "libblis", "libblas"})
      if (std::string path = mapped_library(name); !path.empty()) return path;
    return "none mapped";
  }
  std::string version() const override { return TORCH_VERSION; }
};

}  // namespace

const TorchRuntime& libtorch_runtime() {
  static const Libtorch runtime;
  return runtime;
}

}  // namespace shr
