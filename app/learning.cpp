#include "learning.h"

#include "command_line.h"
#include "shr/detection/torch_runtime.h"

namespace shr::app {

const Learning& learning() {
  using Entry = const Learning* (*)(const char* command_line);
  static const Learning* const plugin =
      reinterpret_cast<Entry>(torch_plugin_symbol("shr_learning"))(command_line().c_str());
  return *plugin;
}

}  // namespace shr::app
