#include "osgCamCtl/levels/OpenArenaLevel.h"

#include <stdlib.h>

#include <osgDB/Options>
#include <osgDB/ReadFile>
#include <osgDB/Registry>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <system_error>

#include "Pk3Archive.h"
#include "camctl/Error.h"
#include "osgCamCtl/levels/BspLevelGeometry.h"
#include "osgCamCtl/levels/BspRenderFilter.h"
#include "osgCamCtl/levels/BspRepair.h"
#include "osgCamCtl/levels/BspTextureLookup.h"

namespace osgCamCtl {
namespace fs = std::filesystem;
using detail::Pk3Archive;
namespace {

// The folders of the archives that hold the images a map's surfaces name: textures/
// (walls, floors), models/mapobjects/ (torches, lamps placed as map models), env/
// (skies), gfx/ (effects). Unpacked together once per data folder (~200 MB, ~2 s)
// instead of per map: simpler than resolving each map's shader lump, and shared.
constexpr std::array<const char*, 4> kImageFolders = {"textures/", "models/mapobjects/", "env/",
                                                      "gfx/"};

bool isImage(const std::string& member) {
  return std::any_of(kImageFolders.begin(), kImageFolders.end(),
                     [&](const char* folder) { return member.starts_with(folder); });
}

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

std::string hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(v));
  return text;
}

// Staging folders left by a process that was killed mid-unpack: anything named *.tmp-*
// older than an hour (a live unpack takes seconds).
void removeStaleTemporaries(const fs::path& dir) {
  std::error_code error;
  const auto cutoff = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error)) {
    if (entry.path().filename().string().find(".tmp-") == std::string::npos) continue;
    if (const auto time = entry.last_write_time(error); !error && time < cutoff)
      fs::remove_all(entry.path(), error);
  }
}

// A fresh folder next to where its contents will be renamed to (same file system);
// removed with everything in it unless released.
class TempDir {
 public:
  TempDir(const fs::path& parent, const std::string& prefix) {
    std::string pattern = (parent / (prefix + ".tmp-XXXXXX")).string();
    if (!mkdtemp(pattern.data()))
      throw camctl::Error("cannot write the OpenArena cache folder " + quoted(parent) + ": " +
                          std::strerror(errno));
    _path = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    if (!_path.empty()) fs::remove_all(_path, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return _path; }

 private:
  fs::path _path;
};

void createDirectories(const fs::path& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir))
    throw camctl::Error("cannot write the OpenArena cache folder " + quoted(dir) + ": " +
                        (error ? error.message() : "not a folder"));
}

// Renames `from` onto `to`; if another process got there first (a non-empty folder is in
// the way) that copy is as good as ours and is kept.
void publish(const fs::path& from, const fs::path& to) {
  if (std::rename(from.c_str(), to.c_str()) == 0) return;
  const int error = errno;
  if ((error == EEXIST || error == ENOTEMPTY) && fs::exists(to)) return;
  throw camctl::Error("cannot write the OpenArena cache folder " + quoted(to.parent_path()) +
                      ": renaming " + quoted(from) + " failed: " + std::strerror(error));
}

const char* environment(const char* name) {
  const char* value = std::getenv(name);
  return value && *value ? value : nullptr;
}

}  // namespace

fs::path OpenArenaLevel::defaultDataDir() {
  if (const char* dir = environment("CAMCTL_OPENARENA_DIR")) return dir;
  return "/usr/share/games/openarena/baseoa";
}

fs::path OpenArenaLevel::defaultCacheDir() {
  if (const char* dir = environment("CAMCTL_CACHE_DIR")) return dir;
  // XDG base directory spec: a relative XDG_CACHE_HOME is invalid and ignored.
  if (const char* xdg = environment("XDG_CACHE_HOME"); xdg && fs::path(xdg).is_absolute())
    return fs::path(xdg) / "camctl" / "openarena";
  if (const char* home = environment("HOME")) return fs::path(home) / ".cache/camctl/openarena";
  throw camctl::Error(
      "no cache folder for OpenArena maps: set CAMCTL_CACHE_DIR, XDG_CACHE_HOME or HOME");
}

OpenArenaLevel::OpenArenaLevel(fs::path cacheDir, fs::path dataDir)
    : _dataDir(fs::absolute(dataDir.empty() ? defaultDataDir() : dataDir).lexically_normal()),
      _cacheDir(fs::absolute(cacheDir.empty() ? defaultCacheDir() : cacheDir).lexically_normal()) {
  const std::string hint =
      " (install the openarena-data and openarena-081-maps packages or set "
      "CAMCTL_OPENARENA_DIR to a baseoa folder)";
  std::error_code error;
  if (!fs::is_directory(_dataDir, error))
    throw camctl::Error("OpenArena data folder " + quoted(_dataDir) + " not found" + hint);

  // Quake 3 searches the archives in alphabetical order, later ones overriding earlier
  // ones (pak6-patch085.pk3 replaces maps of pak1-maps.pk3).
  std::vector<fs::path> paths;
  fs::directory_iterator entries(_dataDir, error);
  if (error)
    throw camctl::Error("cannot read the OpenArena data folder " + quoted(_dataDir) + ": " +
                        error.message());
  for (const fs::directory_entry& entry : entries) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".pk3" && entry.is_regular_file(error)) paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  if (paths.empty())
    throw camctl::Error("OpenArena data folder " + quoted(_dataDir) + " holds no .pk3 archives" +
                        hint);

  std::uint64_t id = 1469598103934665603ull;  // FNV-1a over names, sizes and times
  auto mix = [&id](const std::string& bytes) {
    for (unsigned char c : bytes) {
      id ^= c;
      id *= 1099511628211ull;
    }
  };
  mix(_dataDir.string());
  for (const fs::path& path : paths) {
    mix(path.filename().string());
    mix(std::to_string(fs::file_size(path, error)));
    mix(std::to_string(fs::last_write_time(path, error).time_since_epoch().count()));

    Archive archive{path, false};
    for (const std::string& member : Pk3Archive(path).names()) {
      archive.hasImages = archive.hasImages || isImage(member);
      // maps/NAME.bsp, directly in maps/.
      const fs::path memberPath(member);
      if (member.starts_with("maps/") && memberPath.parent_path() == "maps" &&
          memberPath.extension() == ".bsp") {
        const std::string name = memberPath.stem().string();
        auto it = std::find_if(_maps.begin(), _maps.end(),
                               [&](const MapEntry& m) { return m.name == name; });
        if (it == _maps.end())
          _maps.push_back({name, _archives.size(), member});
        else
          *it = {name, _archives.size(), member};  // a later archive overrides
      }
    }
    _archives.push_back(std::move(archive));
  }
  _sourceId = hex(id);
  std::sort(_maps.begin(), _maps.end(),
            [](const MapEntry& a, const MapEntry& b) { return a.name < b.name; });
}

std::vector<std::string> OpenArenaLevel::mapNames() const {
  std::vector<std::string> names;
  for (const MapEntry& m : _maps) names.push_back(m.name);
  return names;
}

bool OpenArenaLevel::hasMap(const std::string& name) const {
  return std::any_of(_maps.begin(), _maps.end(), [&](const MapEntry& m) { return m.name == name; });
}

const OpenArenaLevel::MapEntry& OpenArenaLevel::find(const std::string& name) const {
  for (const MapEntry& m : _maps)
    if (m.name == name) return m;
  std::string examples;
  for (std::size_t i = 0; i < _maps.size() && i < 5; ++i)
    examples += (i ? ", " : "") + _maps[i].name;
  throw camctl::Error("unknown OpenArena map '" + name + "': not among the " +
                      std::to_string(_maps.size()) + " maps in " + quoted(_dataDir) +
                      (examples.empty() ? "" : " (" + examples + ", ...)") +
                      "; `camctl-openarena list` prints them");
}

OpenArenaLevel::Unpacked OpenArenaLevel::unpack(const std::string& name) const {
  const MapEntry& map = find(name);
  Unpacked result;
  // One folder per archive set, so a changed data folder never reuses a stale cache.
  result.root = _cacheDir / _sourceId;
  result.bsp = result.root / "maps" / (name + ".bsp");

  std::error_code error;  // a failed status query reads as "not there yet"
  createDirectories(_cacheDir);
  if (!fs::is_directory(result.root, error)) {
    removeStaleTemporaries(_cacheDir);
    TempDir staging(_cacheDir, _sourceId);
    for (const Archive& archive : _archives)  // in search order: later files overwrite
      if (archive.hasImages) Pk3Archive(archive.path).extract(isImage, staging.path());
    createDirectories(staging.path() / "maps");
    // mkdtemp made it private (0700); the cache holds nothing secret.
    using fs::perms;
    fs::permissions(staging.path(),
                    perms::owner_all | perms::group_read | perms::group_exec | perms::others_read |
                        perms::others_exec,
                    error);
    publish(staging.path(), result.root);
    result.extracted = true;
  }

  if (!fs::is_regular_file(result.bsp, error)) {
    createDirectories(result.root / "maps");
    removeStaleTemporaries(result.root / "maps");
    TempDir staging(result.root / "maps", name);
    const Pk3Archive archive(_archives[map.archive].path);
    const auto isMap = [&](const std::string& member) { return member == map.entry; };
    const fs::path unpacked = staging.path() / map.entry;
    if (archive.extract(isMap, staging.path()) == 0 || !fs::is_regular_file(unpacked, error))
      throw camctl::Error("cannot unpack " + map.entry + " from the OpenArena archive " +
                          quoted(archive.path()) + ": it holds no such file");
    if (std::rename(unpacked.c_str(), result.bsp.c_str()) != 0)
      throw camctl::Error("cannot write the OpenArena cache folder " +
                          quoted(result.bsp.parent_path()) + ": " + std::strerror(errno));
    result.extracted = true;
  }
  return result;
}

osg::ref_ptr<osg::MatrixTransform> OpenArenaLevel::load(const std::string& name,
                                                        Surfaces surfaces) const {
  const Unpacked unpacked = unpack(name);

  osg::ref_ptr<osgDB::Options> options = new osgDB::Options;
  options->getDatabasePathList().push_front(unpacked.root.string());
  osg::ref_ptr<osg::Node> bsp;
  {
    // Textures from the cache root, by the extension that exists (BspTextureLookup).
    BspTextureLookup textures(unpacked.bsp);
    bsp = osgDB::readRefNodeFile(unpacked.bsp.string(), options.get());
  }
  if (!bsp) {
    const bool plugin = osgDB::Registry::instance()->getReaderWriterForExtension("bsp");
    throw camctl::Error("cannot read OpenArena map '" + name + "' from " + quoted(unpacked.bsp) +
                        (plugin ? ": not a Quake 3 BSP file that OSG's bsp plugin reads"
                                : ": OSG's bsp plugin (osgdb_bsp) is not installed"));
  }

  BspRepair::apply(*bsp);
  // Only what Quake 3 draws, skies and shader-script surfaces with their images.
  if (surfaces == Surfaces::AsQuake)
    BspRenderFilter::apply(*bsp, BspLevelGeometry::read(unpacked.bsp, {.dataDir = _dataDir}));

  // Units: Quake units are inches (kMetresPerUnit). OSG's Q3BSPReader already multiplies
  // every vertex by 0.0254 and negates y, which mirrors the level; scaling y by -1 undoes
  // the mirror, so the coordinates below are exactly Quake's times kMetresPerUnit.
  osg::ref_ptr<osg::MatrixTransform> level =
      new osg::MatrixTransform(osg::Matrixd::scale(1.0, -1.0, 1.0));
  level->setName(name);
  level->addChild(bsp);
  return level;
}

}  // namespace osgCamCtl
