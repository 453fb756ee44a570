#include "common/RunTool.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include "camctl/Error.h"

namespace camctl::cli {

int runTool(std::string_view tool, const std::function<int()>& body) {
  auto fail = [&](std::string message) {
    std::replace(message.begin(), message.end(), '\n', ' ');  // always exactly one line
    std::fprintf(stderr, "%.*s: %s\n", static_cast<int>(tool.size()), tool.data(), message.c_str());
    return 2;
  };
  try {
    return body();
  } catch (const camctl::Error& error) {
    return fail(error.what());
  } catch (const std::exception& error) {
    return fail(error.what());
  }
}

}  // namespace camctl::cli
