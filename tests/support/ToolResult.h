#pragma once
// What a CLI test gets back from running a tool: exit status and captured output.
#include <sstream>
#include <string>
#include <vector>

#include "TestFiles.h"

namespace camctl_test {

struct ToolResult {
  int status = -1;  // exit status, or 128 + signal
  std::string out, err;
  std::vector<std::string> errLines() const {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
};

}  // namespace camctl_test
