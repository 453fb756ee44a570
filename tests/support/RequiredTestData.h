#pragma once
// No silent skips (#17 "no silent green"): what a test needs from outside its own code — a
// Debian package's data (OpenArena maps, python3-skimage's photographs), the AprilTag photos
// scripts/install-deps.sh fetches, a tool or plugin of this build — is required. Missing,
// it fails the test, saying which package or step provides it. Only a build configured with
// -DCAMCTL_OPTIONAL_TEST_DATA=ON (for developers without those packages) skips instead.
#include <gtest/gtest.h>

// Set by the camctl_test_data target (tests/CMakeLists.txt); strict without it.
#ifndef CAMCTL_OPTIONAL_TEST_DATA
#define CAMCTL_OPTIONAL_TEST_DATA 0
#endif

namespace camctl_test {

inline constexpr bool kOptionalTestData = CAMCTL_OPTIONAL_TEST_DATA != 0;

}  // namespace camctl_test

// In a test body or SetUp(): unless `available`, fails the test (skips it in an
// optional-data build) with "<what> is missing: <provider>". `what` and `provider` are
// anything a gtest message streams (e.g. "photos in " << folder).
#define CAMCTL_REQUIRE_TEST_DATA(available, what, provider)                        \
  do {                                                                             \
    if (!(available)) {                                                            \
      if (camctl_test::kOptionalTestData)                                          \
        GTEST_SKIP() << what << " is missing: " << provider                        \
                     << " (optional in this build: CAMCTL_OPTIONAL_TEST_DATA=ON)"; \
      else                                                                         \
        GTEST_FAIL() << what << " is missing: " << provider                        \
                     << " (to skip such tests instead, configure with "            \
                        "-DCAMCTL_OPTIONAL_TEST_DATA=ON)";                         \
    }                                                                              \
  } while (false)
