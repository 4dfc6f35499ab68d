// The torch runtime (shr/detection/torch_runtime.h) on libtorch: what the plugin
// libshr_torch.so hands out.
#pragma once

#include "shr/detection/torch_runtime.h"

namespace shr {

const TorchRuntime& libtorch_runtime();

}  // namespace shr
