#pragma once
// The command line of camctl-ar (CLI11; camctl-ar --help lists the options).
#include <optional>

#include "camctl/ar/ArOptions.h"

namespace camctl::ar {

// The options of a run; nullopt when --help/-h was given (the help is printed). Throws
// camctl::Error naming the option for anything wrong or missing.
std::optional<ArOptions> parseCommandLine(int argc, const char* const* argv);

}  // namespace camctl::ar
