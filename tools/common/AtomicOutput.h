#pragma once
// An output file that appears only when complete: it is written under a hidden temporary
// name in its final folder (".NAME.tmp-XXXXXX.EXT", keeping the extension so that OpenCV
// picks the container) and renamed by commit(). Destroyed without commit() (an error, an
// interrupt that discards), it removes the temporary: no partial output is ever left.
#include <filesystem>
#include <string>

namespace camctl::common {

class AtomicOutput {
 public:
  // Throws camctl::Error("cannot write output 'NAME': WHY") when the folder is missing,
  // the name is a folder, or the temporary cannot be created (read-only folder, ...).
  explicit AtomicOutput(const std::string& path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::filesystem::path& temporary() const { return _temporary; }
  const std::filesystem::path& final() const { return _final; }
  // Renames the temporary to the final name; throws camctl::Error if that fails.
  void commit();
  // Removes the temporary now.
  void discard() noexcept;
  bool committed() const { return _committed; }

  [[noreturn]] void fail(const std::string& why) const;

 private:
  std::filesystem::path _final, _temporary;
  bool _committed = false;
};

}  // namespace camctl::common
