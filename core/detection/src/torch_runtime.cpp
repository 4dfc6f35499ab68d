#include "shr/detection/torch_runtime.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "shr/common/plugin.h"

namespace shr {

void* torch_plugin_symbol(const char* symbol) {
  if (!SHR_WITH_TORCH)
    throw std::runtime_error(std::string("this build has no libtorch (configured with SHR_WITH_TORCH=OFF): ") +
                             "networks cannot run and nothing can be trained; rebuild with -DSHR_WITH_TORCH=ON");
  setenv("OMP_WAIT_POLICY", "passive", /*overwrite=*/0);
  return plugin_symbol(kTorchPlugin, symbol);
}

const TorchRuntime& torch_runtime() {
  using Entry = const TorchRuntime* (*)();
  static const TorchRuntime* const runtime = reinterpret_cast<Entry>(torch_plugin_symbol("shr_torch_runtime"))();
  return *runtime;
}

}  // namespace shr
