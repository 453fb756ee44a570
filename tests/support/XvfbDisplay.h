#pragma once
// An X server of its own for the windowed tests and bench_viewer: starts Xvfb (Debian's
// xvfb, installed by scripts/install-deps.sh) on the first free display number from :90
// up, with -nolisten tcp and a black root window, waits until a client can connect, and
// stops it at the end. A missing or failing Xvfb throws std::runtime_error with a message
// that says so: in CI it is installed, so the tests fail rather than skip.
#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace camctl_test {

class XvfbDisplay {
 public:
  static constexpr int kFirstDisplay = 90;
  static constexpr int kDisplays = 40;  // :90 .. :129
  static constexpr std::chrono::seconds kStartTimeout{20};

  // `program`: the Xvfb binary (found on PATH when it has no '/').
  explicit XvfbDisplay(int width = 640, int height = 480, const std::string& program = "Xvfb") {
    std::string why = "no free display number in :" + std::to_string(kFirstDisplay) + "..";
    for (int number = kFirstDisplay; number < kFirstDisplay + kDisplays; ++number) {
      if (std::filesystem::exists(socket(number)) ||
          std::filesystem::exists("/tmp/.X" + std::to_string(number) + "-lock"))
        continue;
      const int status = start(program, number, width, height);
      if (status == kStarted) return;
      if (status == 127)
        throw std::runtime_error("cannot start Xvfb: '" + program +
                                 "' not found (scripts/install-deps.sh installs xvfb)");
      why = "Xvfb on :" + std::to_string(number) + " exited with status " + std::to_string(status);
      // Another process may have taken the number meanwhile: try the next one.
    }
    throw std::runtime_error("cannot start Xvfb: " + why);
  }
  ~XvfbDisplay() {
    if (_pid <= 0) return;
    kill(_pid, SIGTERM);
    waitpid(_pid, nullptr, 0);
  }
  XvfbDisplay(const XvfbDisplay&) = delete;
  XvfbDisplay& operator=(const XvfbDisplay&) = delete;

  // ":90", the value for DISPLAY.
  const std::string& name() const { return _name; }

 private:
  static constexpr int kStarted = -1;

  static std::string socket(int number) { return "/tmp/.X11-unix/X" + std::to_string(number); }

  // kStarted, or the exit status of an Xvfb that did not come up.
  int start(const std::string& program, int number, int width, int height) {
    // append(), not ":" + ...: GCC 12 warns falsely (-Wrestrict) about the latter.
    const std::string display = std::string(":").append(std::to_string(number));
    const std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
    std::vector<const char*> argv{program.c_str(), display.c_str(), "-nolisten", "tcp",
                                  "-br",           "-screen",       "0",         screen.c_str(),
                                  nullptr};
    _pid = fork();
    if (_pid == 0) {
      const int null = open("/dev/null", O_WRONLY);
      if (null >= 0) dup2(null, 1), dup2(null, 2);
      execvp(program.c_str(), const_cast<char* const*>(argv.data()));
      _exit(127);
    }
    if (_pid < 0) throw std::runtime_error("cannot start Xvfb: fork failed");
    const auto deadline = std::chrono::steady_clock::now() + kStartTimeout;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (waitpid(_pid, &status, WNOHANG) == _pid) {
        _pid = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      if (ownsLock(number) && connects(number)) {
        _name = display;
        return kStarted;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(_pid, SIGKILL);
    waitpid(_pid, nullptr, 0);
    _pid = -1;
    throw std::runtime_error("cannot start Xvfb: no connection to " + display + " after " +
                             std::to_string(kStartTimeout.count()) + " s");
  }

  // The display's lock names our Xvfb: not one that another process started on the same
  // number a moment earlier (ours then exits, "server already active").
  bool ownsLock(int number) const {
    std::ifstream lock("/tmp/.X" + std::to_string(number) + "-lock");
    long pid = 0;
    return lock >> pid && pid == _pid;
  }

  // The server accepts connections on its socket (what XOpenDisplay needs first).
  static bool connects(int number) {
    const std::string path = socket(number);
    if (!std::filesystem::exists(path)) return false;
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    path.copy(address.sun_path, sizeof address.sun_path - 1);
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    const bool ok =
        fd >= 0 && connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
    if (fd >= 0) close(fd);
    return ok;
  }

  pid_t _pid = -1;
  std::string _name;
};

}  // namespace camctl_test
