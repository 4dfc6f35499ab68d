// Plugins load on first use: libtorch (through the torch plugin) is not in a process that has
// run no network, and is there once one is asked for.
#include "shr/common/plugin.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "shr/detection/torch_runtime.h"

namespace shr {
namespace {

TEST(Plugin, AMissingPluginIsAnErrorNamingItAndWhereItWasLookedFor) {
  try {
    plugin_symbol("libshr_no_such_plugin.so", "entry");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("libshr_no_such_plugin.so"), std::string::npos) << what;
    EXPECT_NE(what.find("SHR_PLUGIN_DIR"), std::string::npos) << what;
    for (const std::string& dir : plugin_dirs()) EXPECT_NE(what.find(dir), std::string::npos) << what;
  }
}

TEST(Plugin, AMissingEntryPointIsAnErrorNamingIt) {
  EXPECT_THROW(
      {
        try {
          torch_plugin_symbol("shr_no_such_entry");
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("shr_no_such_entry"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
}

// The core tests link no libtorch: it is mapped only after the torch runtime is asked for.
TEST(TorchPlugin, LibtorchIsMappedOnlyOnceTheRuntimeIsAskedFor) {
  EXPECT_EQ(mapped_library("libtorch_cpu"), "") << "libtorch was loaded at start";
  const TorchRuntime& runtime = torch_runtime();
  EXPECT_NE(mapped_library("libtorch_cpu"), "");
  EXPECT_FALSE(runtime.version().empty());
  // libtorch's matrix products run on a BLAS library that is mapped from a file.
  const std::string blas = runtime.blas();
  EXPECT_TRUE(std::filesystem::exists(blas)) << blas;
  // Set before libtorch's OpenMP runtime read it (unless the user had set it).
  ASSERT_NE(std::getenv("OMP_WAIT_POLICY"), nullptr);
}

TEST(Plugin, MappedLibraryFindsWhatTheProcessLinks) {
  EXPECT_NE(mapped_library("libstdc++"), "");
  EXPECT_EQ(mapped_library("libshr_no_such_library"), "");
}

}  // namespace
}  // namespace shr
