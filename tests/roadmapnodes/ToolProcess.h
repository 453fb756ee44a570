#pragma once
// Runs a built camctl tool with fork/exec (arguments unquoted, stdout/stderr captured in
// files) and waits for it with a timeout, for the CLI tests.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "../support/ToolResult.h"

namespace roadmap_test {

inline camctl_test::ToolResult runTool(const std::string& binary,
                                       const std::vector<std::string>& args,
                                       const std::filesystem::path& logs,
                                       std::chrono::seconds timeout = std::chrono::seconds(120)) {
  const std::filesystem::path out = logs / "stdout.txt", err = logs / "stderr.txt";
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0 || dup2(o, 1) < 0 || dup2(e, 2) < 0) _exit(126);
    std::vector<char*> argv{const_cast<char*>(binary.c_str())};
    for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  camctl_test::ToolResult result;
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = camctl_test::readText(out);
  result.err = camctl_test::readText(err);
  return result;
}

}  // namespace roadmap_test
