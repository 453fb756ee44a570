#include "camctl/AtomicOutput.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <random>

#include "camctl/Error.h"

namespace fs = std::filesystem;

namespace camctl {

namespace {

// The live temporaries, for removal from a signal handler: fixed storage, claimed and
// released with atomics only (no allocation, no lock in the handler).
constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;
std::array<std::atomic<bool>, kSlots> claimed{};
std::array<std::atomic<bool>, kSlots> live{};
std::array<std::array<char, kPathBytes>, kSlots> paths{};

int listTemporary(const fs::path& path) {
  const std::string& text = path.native();
  if (text.size() >= kPathBytes) return -1;  // not listed: still removed on every other path
  for (int slot = 0; slot < kSlots; ++slot) {
    bool expected = false;
    if (!claimed[slot].compare_exchange_strong(expected, true)) continue;
    std::memcpy(paths[slot].data(), text.c_str(), text.size() + 1);
    live[slot].store(true);
    return slot;
  }
  return -1;
}

void unlistTemporary(int slot) {
  if (slot < 0) return;
  live[slot].store(false);
  claimed[slot].store(false);
}

}  // namespace

void AtomicOutput::removeTemporaries() noexcept {
  for (int slot = 0; slot < kSlots; ++slot)
    if (live[slot].load()) ::unlink(paths[slot].data());
}

AtomicOutput::AtomicOutput(const fs::path& path, std::string what, std::string name)
    : _final(path), _what(std::move(what)), _name(name.empty() ? path.string() : std::move(name)) {
  std::error_code error;
  if (path.empty()) fail("empty file name");
  const fs::file_status status = fs::status(_final, error);
  if (fs::is_directory(status)) fail("is a directory");
  if (fs::exists(status) && !fs::is_regular_file(status))
    fail("is not a regular file (a device, FIFO or socket is never replaced)");
  const fs::path folder = _final.parent_path().empty() ? fs::path(".") : _final.parent_path();
  if (!fs::exists(folder, error)) fail("folder '" + folder.string() + "' does not exist");
  if (!fs::is_directory(folder, error)) fail("'" + folder.string() + "' is not a folder");
  // The final file's permissions when it exists; a new file's (0666 less the umask) else.
  struct stat existing {};
  const bool replaces = ::stat(_final.c_str(), &existing) == 0;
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
      if (replaces) ::fchmod(fd, existing.st_mode & 07777);
      ::close(fd);
      _temporary = temporary;
      _slot = listTemporary(_temporary);
      return;
    }
    if (errno != EEXIST) fail(std::strerror(errno));
  }
  fail("cannot create a temporary file next to it");
}

AtomicOutput::~AtomicOutput() {
  if (!_committed) discard();
  unlistTemporary(_slot);
}

void AtomicOutput::fail(const std::string& why) const {
  throw Error("cannot write " + _what + " '" + _name + "': " + why);
}

void AtomicOutput::refuseInput(const fs::path& input) const {
  struct stat in {
  }, out{};
  if (::stat(input.c_str(), &in) != 0 || ::stat(_final.c_str(), &out) != 0) return;
  if (in.st_dev == out.st_dev && in.st_ino == out.st_ino)
    fail("it is the input '" + input.string() + "' (an output never overwrites an input)");
}

void AtomicOutput::write(std::string_view bytes) const {
  const int fd = ::open(_temporary.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) fail(std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int why = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail(std::string("write failed: ") + std::strerror(why));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) fail(std::string("write failed: ") + std::strerror(errno));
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
  unlistTemporary(_slot);
  _slot = -1;
}

void AtomicOutput::discard() noexcept {
  if (_temporary.empty() || _committed) return;
  std::error_code error;
  fs::remove(_temporary, error);
}

}  // namespace camctl
