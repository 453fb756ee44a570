#pragma once
// A full disk without a small file system: a tool run under a file-size limit (bash's
// `ulimit -f`, in KiB) has every write past the limit fail (EFBIG), as on a full disk, and
// must notice that on its own; camctl's programs ignore SIGXFSZ (common/RunTool) so that
// the write fails instead of the signal killing them.
#include <string>
#include <vector>

namespace camctl_test {

struct Command {
  std::string program;
  std::vector<std::string> args;
};

inline Command withFileSizeLimit(int kib, const std::string& program,
                                 const std::vector<std::string>& args) {
  Command command{"/bin/bash",
                  {"-c", "ulimit -f " + std::to_string(kib) + " && exec \"$0\" \"$@\"", program}};
  command.args.insert(command.args.end(), args.begin(), args.end());
  return command;
}

}  // namespace camctl_test
