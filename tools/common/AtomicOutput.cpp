#include "common/AtomicOutput.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>

#include "camctl/Error.h"

namespace fs = std::filesystem;

namespace camctl::common {

AtomicOutput::AtomicOutput(const std::string& path) : _final(path) {
  std::error_code error;
  if (path.empty()) fail("empty file name");
  if (fs::is_directory(_final, error)) fail("is a folder");
  const fs::path folder = _final.parent_path().empty() ? fs::path(".") : _final.parent_path();
  if (!fs::exists(folder, error)) fail("folder '" + folder.string() + "' does not exist");
  if (!fs::is_directory(folder, error)) fail("'" + folder.string() + "' is not a folder");
  static constexpr char kLetters[] =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::mt19937 random{std::random_device{}()};
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string tag;
    for (int i = 0; i < 6; ++i) tag += kLetters[random() % (sizeof kLetters - 1)];
    const fs::path temporary = folder / std::string(".")
                                            .append(_final.stem().string())
                                            .append(".tmp-")
                                            .append(tag)
                                            .append(_final.extension().string());
    // O_EXCL: never reuse (or follow a link to) somebody else's file.
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      _temporary = temporary;
      return;
    }
    if (errno != EEXIST) fail(std::strerror(errno));
  }
  fail("cannot create a temporary file next to it");
}

AtomicOutput::~AtomicOutput() {
  if (!_committed) discard();
}

void AtomicOutput::fail(const std::string& why) const {
  throw Error("cannot write output '" + _final.string() + "': " + why);
}

void AtomicOutput::commit() {
  if (_committed) return;
  std::error_code error;
  fs::rename(_temporary, _final, error);
  if (error) {
    discard();
    fail("cannot rename the temporary file: " + error.message());
  }
  _committed = true;
}

void AtomicOutput::discard() noexcept {
  if (_temporary.empty()) return;
  std::error_code error;
  fs::remove(_temporary, error);
}

}  // namespace camctl::common
