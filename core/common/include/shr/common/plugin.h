// Shared libraries the process loads only when it needs them (dlopen): libtorch costs a
// process ~0.6 s of CPU to load, which the viewer and the commands that run no network should
// not pay. A plugin is looked for, in this order, in $SHR_PLUGIN_DIR, beside the executable
// (the build tree's layout), in BIN/../lib/shr-studio (the installed layout), in the build tree
// that made it (tests, and programs that link the libraries as built) and in the configured
// install prefix's lib/shr-studio (programs that link the installed libraries).
#pragma once

#include <string>
#include <vector>

namespace shr {

// The folders searched for plugins, in order.
std::vector<std::string> plugin_dirs();

// The entry point `symbol` of the plugin `file_name` (e.g. "libshr_torch.so"), loading the
// plugin on first use (thread-safe; never unloaded). Throws std::runtime_error naming the
// plugin, every folder tried and the loader's message when it is not found or does not load.
void* plugin_symbol(const std::string& file_name, const char* symbol);

// The path of the first shared library mapped into this process whose file name contains
// `name` (read from /proc/self/maps); empty when there is none.
std::string mapped_library(const std::string& name);

}  // namespace shr
