#pragma once
// An output file that appears only when complete: it is written under a hidden temporary
// name in its final folder (".NAME.tmp-XXXXXX.EXT", keeping the extension so that OpenCV
// picks the container; created with O_EXCL and the final file's permissions) and renamed
// by commit(). Destroyed without commit() (an error, an exception), it removes the
// temporary: no partial output is ever left. The one implementation of "write to a
// temporary, rename on success" (roadmap files, .cube files, every tool's outputs).
//
// What it refuses, before anything is written: an existing output that is not a regular
// file (a folder, device, FIFO or socket is never replaced by a rename), and, through
// refuseInput(), an output that is the same file as an input (same device and inode,
// links followed), so a tool never overwrites what it reads.
//
// Live temporaries are listed for removeTemporaries(), which a program's signal handlers
// call (async-signal-safe) so that SIGINT, SIGTERM, SIGHUP or SIGPIPE leave no temporary
// behind either (common/RunTool installs them for the camctl programs).
#include <filesystem>
#include <string>
#include <string_view>

namespace camctl {

class AtomicOutput {
 public:
  // Throws camctl::Error("cannot write WHAT 'NAME': WHY") when the name is empty, a folder
  // or another non-regular file, its folder is missing, or the temporary cannot be created.
  // NAME is `name` when given (e.g. the frame pattern one file of which this is), else `path`.
  explicit AtomicOutput(const std::filesystem::path& path, std::string what = "output",
                        std::string name = {});
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::filesystem::path& temporary() const { return _temporary; }
  const std::filesystem::path& final() const { return _final; }
  // Throws camctl::Error when `input` is the output file itself (nothing for inputs that
  // do not exist: their readers report them).
  void refuseInput(const std::filesystem::path& input) const;
  // Writes `bytes` to the temporary; throws camctl::Error when not all of them reach the
  // disk (disk full, I/O error).
  void write(std::string_view bytes) const;
  // Renames the temporary to the final name; throws camctl::Error if that fails.
  void commit();
  // Removes the temporary now.
  void discard() noexcept;
  bool committed() const { return _committed; }

  [[noreturn]] void fail(const std::string& why) const;

  // Removes every live temporary of the process (async-signal-safe: for signal handlers).
  static void removeTemporaries() noexcept;

 private:
  std::filesystem::path _final, _temporary;
  std::string _what, _name;
  int _slot = -1;  // in the list of live temporaries
  bool _committed = false;
};

}  // namespace camctl
