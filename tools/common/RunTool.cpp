#include "common/RunTool.h"

#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include "camctl/AtomicOutput.h"
#include "camctl/Error.h"

namespace camctl::cli {

namespace {

// Interrupted, terminated, hung up or writing into a closed pipe: the temporaries of the
// outputs go, then the signal does what it would have done.
extern "C" void removeTemporariesAndRaise(int signal) {
  AtomicOutput::removeTemporaries();
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

void removeTemporariesOnSignals() {
  for (const int signal : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
    struct sigaction current {};
    if (::sigaction(signal, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
    struct sigaction action {};
    action.sa_handler = removeTemporariesAndRaise;
    sigemptyset(&action.sa_mask);
    ::sigaction(signal, &action, nullptr);
  }
}

}  // namespace

int runTool(std::string_view tool, const std::function<int()>& body) {
  auto fail = [&](std::string message) {
    std::replace(message.begin(), message.end(), '\n', ' ');  // always exactly one line
    std::fprintf(stderr, "%.*s: %s\n", static_cast<int>(tool.size()), tool.data(), message.c_str());
    return 2;
  };
  removeTemporariesOnSignals();  // a tool's own handlers (set later) take precedence
  // Past the file-size limit (ulimit -f) a write fails with EFBIG like on a full disk, and
  // the outputs' checks report it, instead of SIGXFSZ killing the tool mid-file.
  ::signal(SIGXFSZ, SIG_IGN);
  try {
    return body();
  } catch (const camctl::Error& error) {
    return fail(error.what());
  } catch (const std::exception& error) {
    return fail(error.what());
  }
}

}  // namespace camctl::cli
