#include "Pk3Archive.h"

#include <zip.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "camctl/Error.h"

namespace osgCamCtl::detail {
namespace fs = std::filesystem;
namespace {

std::string quoted(const fs::path& p) {
  std::string text = p.string();  // built in place: GCC 12 misreads "'" + s as overlapping
  text.insert(text.begin(), '\'');
  text.push_back('\'');
  return text;
}

std::string describe(int code) {
  zip_error_t error;
  zip_error_init_with_code(&error, code);
  std::string text = zip_error_strerror(&error);
  zip_error_fini(&error);
  return text;
}

// Member names come from the archive: refuse those that would write outside the folder.
bool staysInside(const std::string& name) {
  const fs::path path(name);
  return !name.empty() && !path.is_absolute() &&
         std::none_of(path.begin(), path.end(), [](const fs::path& part) { return part == ".."; });
}

void createDirectories(const fs::path& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error)
    throw camctl::Error("cannot create the folder " + quoted(dir) + ": " + error.message());
}

}  // namespace

Pk3Archive::Pk3Archive(const fs::path& path) : _path(path) {
  int code = ZIP_ER_OK;
  _archive = zip_open(path.c_str(), ZIP_RDONLY, &code);
  if (!_archive)
    throw camctl::Error("cannot read the pk3 archive " + quoted(path) + ": " + describe(code));
}

Pk3Archive::~Pk3Archive() {
  zip_discard(_archive);  // opened read-only: nothing to write back
}

std::vector<std::string> Pk3Archive::names() const {
  const zip_int64_t count = zip_get_num_entries(_archive, 0);
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(std::max<zip_int64_t>(count, 0)));
  for (zip_int64_t i = 0; i < count; ++i)
    if (const char* name = zip_get_name(_archive, static_cast<zip_uint64_t>(i), ZIP_FL_ENC_GUESS))
      names.emplace_back(name);
  return names;
}

std::size_t Pk3Archive::extract(const std::function<bool(const std::string&)>& wanted,
                                const fs::path& destination) const {
  std::size_t written = 0;
  const zip_int64_t count = zip_get_num_entries(_archive, 0);
  for (zip_int64_t i = 0; i < count; ++i) {
    const char* entry = zip_get_name(_archive, static_cast<zip_uint64_t>(i), ZIP_FL_ENC_GUESS);
    if (!entry || !wanted(entry) || !staysInside(entry)) continue;
    const std::string name(entry);
    const fs::path target = destination / name;
    if (name.back() == '/') {
      createDirectories(target);
      continue;
    }
    createDirectories(target.parent_path());
    extractMember(static_cast<unsigned long long>(i), name, target);
    ++written;
  }
  return written;
}

std::string Pk3Archive::read(const std::string& name, std::size_t maxBytes) const {
  const std::string failure = "cannot read " + name + " from the pk3 archive " + quoted(_path);
  zip_stat_t stat;
  zip_stat_init(&stat);
  if (zip_stat(_archive, name.c_str(), 0, &stat) != 0 || !(stat.valid & ZIP_STAT_SIZE))
    throw camctl::Error(failure + ": " + zip_strerror(_archive));
  if (stat.size > maxBytes)
    throw camctl::Error(failure + ": larger than " + std::to_string(maxBytes) + " bytes");
  std::unique_ptr<zip_file_t, int (*)(zip_file_t*)> member(zip_fopen_index(_archive, stat.index, 0),
                                                           zip_fclose);
  if (!member) throw camctl::Error(failure + ": " + zip_strerror(_archive));
  std::string bytes(static_cast<std::size_t>(stat.size), '\0');
  std::size_t filled = 0;
  while (filled < bytes.size()) {
    const zip_int64_t n = zip_fread(member.get(), bytes.data() + filled, bytes.size() - filled);
    if (n < 0) throw camctl::Error(failure + ": " + zip_file_strerror(member.get()));
    if (n == 0) throw camctl::Error(failure + ": shorter than its directory says");
    filled += static_cast<std::size_t>(n);
  }
  char probe;  // reading to the end makes libzip check the member's CRC
  if (zip_fread(member.get(), &probe, 1) < 0)
    throw camctl::Error(failure + ": " + zip_file_strerror(member.get()));
  return bytes;
}

void Pk3Archive::extractMember(unsigned long long index, const std::string& name,
                               const fs::path& file) const {
  const std::string failure = "cannot unpack " + name + " from the pk3 archive " + quoted(_path);
  std::unique_ptr<zip_file_t, int (*)(zip_file_t*)> member(zip_fopen_index(_archive, index, 0),
                                                           zip_fclose);
  if (!member) throw camctl::Error(failure + ": " + zip_strerror(_archive));
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> out(std::fopen(file.c_str(), "wb"), std::fclose);
  if (!out)
    throw camctl::Error(failure + ": cannot write " + quoted(file) + ": " + std::strerror(errno));
  char buffer[1 << 16];
  for (;;) {
    const zip_int64_t n = zip_fread(member.get(), buffer, sizeof(buffer));
    // libzip checks the member's CRC when it reaches the end: a corrupt member fails here.
    if (n < 0) throw camctl::Error(failure + ": " + zip_file_strerror(member.get()));
    if (n == 0) break;
    if (std::fwrite(buffer, 1, static_cast<std::size_t>(n), out.get()) !=
        static_cast<std::size_t>(n))
      throw camctl::Error(failure + ": cannot write " + quoted(file) + ": " + std::strerror(errno));
  }
  if (std::fclose(out.release()) != 0)
    throw camctl::Error(failure + ": cannot write " + quoted(file) + ": " + std::strerror(errno));
}

}  // namespace osgCamCtl::detail
