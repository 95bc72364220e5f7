// The render tests' main: GoogleTest's, plus --no-int64-atomics (every context without 64-bit
// buffer atomics, as on devices that lack them).
#include <cstring>

#include <gtest/gtest.h>

#include "DefaultScene.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--no-int64-atomics") == 0) oe::test::gInt64Atomics = false;
  return RUN_ALL_TESTS();
}
