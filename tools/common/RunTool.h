#pragma once
// How every camctl CLI ends: runTool() runs the tool's body (which returns the exit status);
// a camctl::Error or std::exception becomes "tool: message" on exactly one line of stderr
// and exit status 2 (bad input). SIGINT, SIGTERM, SIGHUP and SIGPIPE (where the program has
// not set its own handler) first remove every camctl::AtomicOutput temporary, then end the
// program as the signal would: no ".NAME.tmp-*" file is left behind.
#include <functional>
#include <string_view>

namespace camctl::cli {

int runTool(std::string_view tool, const std::function<int()>& body);

}  // namespace camctl::cli
