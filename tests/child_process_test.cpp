#include "shr/common/child_process.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <stdexcept>
#include <string>

namespace shr {
namespace {

TEST(ChildProcess, ReturnsTheBytesIntact) {
  std::string every_byte;
  for (int i = 0; i < 256; ++i) every_byte += static_cast<char>(i);
  EXPECT_EQ(run_in_child_process("bytes", [&] { return every_byte; }), every_byte);
  // Past the pipe's 64 KiB: the parent reads while the child writes.
  std::string large(3 << 20, '\0');
  for (size_t i = 0; i < large.size(); ++i) large[i] = static_cast<char>(i * 7 + i / 4096);
  EXPECT_EQ(run_in_child_process("large", [&] { return large; }), large);
  EXPECT_EQ(run_in_child_process("empty", [] { return std::string(); }), "");
}

TEST(ChildProcess, WhatTheChildChangesStaysInTheChild) {
  int value = 1;
  EXPECT_EQ(run_in_child_process("copy", [&] {
              value = 2;
              return std::to_string(value);
            }),
            "2");
  EXPECT_EQ(value, 1);
}

TEST(ChildProcess, TheChildsErrorComesBackWithItsMessage) {
  try {
    run_in_child_process("m.h5", []() -> std::string { throw std::runtime_error("m.h5: missing dataset 'x'"); });
    FAIL() << "no error";
  } catch (const ChildProcessDied& e) {
    FAIL() << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "m.h5: missing dataset 'x'");
  }
  // Another exception's message, named.
  try {
    run_in_child_process("m.h5", []() -> std::string { throw std::logic_error("no such index"); });
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "m.h5: no such index");
  }
}

TEST(ChildProcess, AChildKilledByASignalIsAnErrorNamingItAndTheParentGoesOn) {
  try {
    run_in_child_process("crafted.h5", []() -> std::string {
      std::raise(SIGSEGV);
      return "never";
    });
    FAIL() << "no error";
  } catch (const ChildProcessDied& e) {
    EXPECT_STREQ(e.what(), "crafted.h5: the child process was killed by signal 11 (segmentation fault)");
    EXPECT_EQ(e.cause(), "signal 11, segmentation fault");
  }
  EXPECT_EQ(run_in_child_process("next", [] { return std::string("still here"); }), "still here");
}

TEST(ChildProcess, AChildThatExitsWithoutAResultIsAClearError) {
  try {
    run_in_child_process("m.h5", []() -> std::string { ::_exit(3); });
    FAIL() << "no error";
  } catch (const ChildProcessDied& e) {
    EXPECT_STREQ(e.what(), "m.h5: the child process exited with status 3 and no result");
    EXPECT_EQ(e.cause(), "exit status 3, no result");
  }
}

}  // namespace
}  // namespace shr
