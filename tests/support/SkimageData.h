#pragma once
// python3-skimage's CC0 photographs (skimage/data/*.png: astronaut, coffee, chelsea, …),
// read from the installed Debian package, never copied into the repository. Their folder
// is found at configure time (CAMCTL_SKIMAGE_DATA_DIR, tests/CMakeLists.txt) or at the
// package's usual place.
#include <filesystem>

#ifndef CAMCTL_SKIMAGE_DATA_DIR
#define CAMCTL_SKIMAGE_DATA_DIR ""
#endif

namespace camctl_test {

// Where the photographs come from, for the message when they are missing.
inline constexpr const char* kSkimageProvider =
    "install the Debian package python3-skimage (scripts/install-deps.sh)";

// The folder of python3-skimage's CC0 photographs, or "" when the package is absent.
inline std::filesystem::path skimageData() {
  std::error_code error;
  for (const std::filesystem::path& candidate :
       {std::filesystem::path(CAMCTL_SKIMAGE_DATA_DIR),
        std::filesystem::path("/usr/lib/python3/dist-packages/skimage/data")}) {
    if (!candidate.empty() && std::filesystem::exists(candidate / "astronaut.png", error))
      return candidate;
  }
  return {};
}

}  // namespace camctl_test
