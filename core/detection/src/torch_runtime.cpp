#include "shr/detection/torch_runtime.h"

#include <cstdlib>

#include "shr/common/plugin.h"

namespace shr {

void* torch_plugin_symbol(const char* symbol) {
  setenv("OMP_WAIT_POLICY", "passive", /*overwrite=*/0);
  return plugin_symbol(kTorchPlugin, symbol);
}

const TorchRuntime& torch_runtime() {
  using Entry = const TorchRuntime* (*)();
  static const TorchRuntime* const runtime = reinterpret_cast<Entry>(torch_plugin_symbol("shr_torch_runtime"))();
  return *runtime;
}

}  // namespace shr
