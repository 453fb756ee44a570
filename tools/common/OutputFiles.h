#pragma once
// The output conventions of the camctl media generators (DESIGN.md "Errors": nothing
// half-written is left behind): an output folder made on demand, and whole files written
// through common/AtomicOutput (a temporary name, renamed on success).
#include <filesystem>
#include <string_view>

namespace camctl::cli {

// Creates `dir` (and its parents) if needed; throws camctl::Error("cannot use output
// directory 'DIR': why") when that fails or `dir` is not a directory.
void makeOutputDirectory(const std::filesystem::path& dir);

// Writes `bytes` to `path` through a temporary and a rename: never a partial file.
// Throws camctl::Error("cannot write output 'PATH': why"), leaving no temporary behind.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace camctl::cli
