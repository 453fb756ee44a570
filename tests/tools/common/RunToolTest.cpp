// common/RunTool: how every camctl program ends — an error is one line on stderr and exit
// status 2 — and what a signal leaves behind: SIGINT, SIGTERM, SIGHUP and SIGPIPE remove the
// program's output temporaries (camctl::AtomicOutput) before it dies of the signal. Each
// case runs in a forked child, as the program would.
#include "common/RunTool.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>

#include "TestFiles.h"
#include "camctl/AtomicOutput.h"
#include "camctl/Error.h"

namespace fs = std::filesystem;

namespace {

// The child's wait status after running `body` under runTool.
int statusOf(const std::function<int()>& body) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(camctl::cli::runTool("tool", body));
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

}  // namespace

TEST(RunTool, ASignalRemovesTheOutputTemporariesThenEndsTheProgram) {
  for (const int signal : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
    camctl_test::TempFolder folder;
    const int status = statusOf([&] {
      camctl::AtomicOutput video(folder.path() / "clip.mp4"), image(folder.path() / "last.png");
      video.write("half a video");
      ::raise(signal);
      return 0;  // not reached: the signal ends the program
    });
    ASSERT_TRUE(WIFSIGNALED(status)) << "signal " << signal;
    EXPECT_EQ(WTERMSIG(status), signal);
    EXPECT_TRUE(camctl_test::listing(folder.path()).empty()) << "signal " << signal;
  }
}

TEST(RunTool, ErrorsAreExitStatusTwo) {
  const int status = statusOf([]() -> int { throw camctl::Error("bad input"); });
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const int fine = statusOf([] { return 0; });
  ASSERT_TRUE(WIFEXITED(fine));
  EXPECT_EQ(WEXITSTATUS(fine), 0);
}
