#pragma once
// One .pk3 (a zip archive) of Quake 3 game data, read with libzip: the member names, and
// members written out below a folder with their archive paths. Errors throw camctl::Error
// naming the archive and, when one is at fault, the member.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

struct zip;

namespace osgCamCtl::detail {

class Pk3Archive {
 public:
  // Opens `path`; a missing file or one that is not a zip archive throws.
  explicit Pk3Archive(const std::filesystem::path& path);
  ~Pk3Archive();
  Pk3Archive(const Pk3Archive&) = delete;
  Pk3Archive& operator=(const Pk3Archive&) = delete;

  const std::filesystem::path& path() const { return _path; }
  // Every member name in the archive's order; folders end with '/'.
  std::vector<std::string> names() const;
  // Writes each member whose name `wanted` accepts to destination / name, creating its
  // folders and replacing a file already there. Returns how many files it wrote. Names
  // that would leave `destination` (absolute, or with a ".." part) are skipped.
  std::size_t extract(const std::function<bool(const std::string&)>& wanted,
                      const std::filesystem::path& destination) const;
  // The bytes of member `name`; throws if it is missing, corrupt or larger than `maxBytes`.
  std::string read(const std::string& name, std::size_t maxBytes) const;

 private:
  void extractMember(unsigned long long index, const std::string& name,
                     const std::filesystem::path& file) const;

  std::filesystem::path _path;
  zip* _archive = nullptr;
};

}  // namespace osgCamCtl::detail
