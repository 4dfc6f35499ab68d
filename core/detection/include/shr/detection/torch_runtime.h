// libtorch behind a plugin (libshr_torch.so: app/torch_plugin.cpp on core/learn): the
// process loads it, and with it libtorch, the first time a network runs, so that the viewer
// and the commands that run no network start without it. The plugin is built with the rest, from the same
// sources and compiler, so this C++ interface is its ABI.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace shr {

// A dense float32 tensor, row-major.
struct FloatTensor {
  std::vector<int64_t> shape;
  std::vector<float> values;
};

// A TorchScript module loaded for inference (no gradients).
class ScriptModule {
 public:
  virtual ~ScriptModule() = default;
  // forward(input): its tensor, or each element of the tuple it returns (nullopt for an
  // element that is not a tensor). Throws std::runtime_error with libtorch's message.
  virtual std::vector<std::optional<FloatTensor>> forward(const FloatTensor& input) const = 0;
};

class TorchRuntime {
 public:
  virtual ~TorchRuntime() = default;
  // Throws std::runtime_error with libtorch's message when `path` is not a TorchScript module.
  virtual std::unique_ptr<ScriptModule> load(const std::string& path) const = 0;
  // libtorch's intra-op threads (process wide; its default here is 1).
  virtual void set_threads(int threads) const = 0;
  // The BLAS library libtorch's matrix products run on (the file mapped), and libtorch's version.
  virtual std::string blas() const = 0;
  virtual std::string version() const = 0;
};

// The plugin's file name.
inline constexpr const char* kTorchPlugin = "libshr_torch.so";

// The entry point `symbol` of the plugin, loading it on first use (thread-safe). Before
// loading it, sets OMP_WAIT_POLICY=passive unless the user set it: libtorch's OpenMP threads
// otherwise spin between operations, measured as 42 % of a policy-training run's CPU. Throws
// std::runtime_error naming the plugin when it cannot be loaded (plugin.h).
void* torch_plugin_symbol(const char* symbol);

// The plugin's runtime (its entry point shr_torch_runtime).
const TorchRuntime& torch_runtime();

}  // namespace shr
