#pragma once
// Runs a built camctl tool as a child process for the CLI tests. fork/exec instead of
// std::system: the arguments go through unquoted (names with spaces or '%'), the
// environment and working folder change for the child only, and the child can be
// signalled. Its stdout and stderr are captured in LOGS/stdout.txt and LOGS/stderr.txt.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "ToolResult.h"

namespace camctl_test {

// Variables set (or replaced) in the child's environment only.
using Environment = std::vector<std::pair<std::string, std::string>>;

class ToolProcess {
 public:
  static constexpr std::chrono::seconds kDefaultTimeout{120};

  // Starts `program` with `args`; `env` and `cwd` (when not empty) apply to the child only.
  ToolProcess(const std::string& program, const std::vector<std::string>& args,
              const std::filesystem::path& logs, const Environment& env = {},
              const std::filesystem::path& cwd = {})
      : _out(logs / "stdout.txt"), _err(logs / "stderr.txt") {
    // Everything the child needs is prepared here: after fork() it only opens, duplicates,
    // sets its environment and folder and execs.
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
    for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    _pid = fork();
    if (_pid == 0) {
      const int out = open(_out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open(_err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out < 0 || err < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0) _exit(126);
      for (const auto& [name, value] : env) setenv(name.c_str(), value.c_str(), 1);
      if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
      execv(program.c_str(), argv.data());
      _exit(127);
    }
  }
  ToolProcess(const ToolProcess&) = delete;
  ToolProcess& operator=(const ToolProcess&) = delete;
  // A child nobody waited for (a test that stopped early) is killed, not left running.
  ~ToolProcess() {
    if (_pid > 0) {
      kill(_pid, SIGKILL);
      waitpid(_pid, nullptr, 0);
    }
  }

  pid_t pid() const { return _pid; }

  // Waits for the exit; a child still running after `timeout` is killed (status 137), so
  // a broken tool fails the test instead of hanging it.
  ToolResult wait(std::chrono::seconds timeout = kDefaultTimeout) {
    if (_pid <= 0) return {};  // fork failed, or waited for already: status -1
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (waitpid(_pid, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        kill(_pid, SIGKILL);
        waitpid(_pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    _pid = -1;
    ToolResult result;
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    result.out = readText(_out);
    result.err = readText(_err);
    return result;
  }

 private:
  std::filesystem::path _out, _err;
  pid_t _pid = -1;
};

// Runs `program` to its end (see ToolProcess).
inline ToolResult runTool(const std::string& program, const std::vector<std::string>& args,
                          const std::filesystem::path& logs, const Environment& env = {},
                          const std::filesystem::path& cwd = {},
                          std::chrono::seconds timeout = ToolProcess::kDefaultTimeout) {
  return ToolProcess(program, args, logs, env, cwd).wait(timeout);
}

}  // namespace camctl_test
