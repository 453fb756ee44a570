#pragma once
// OpenArena (Quake 3) levels as test and benchmark scenes: finds the game data (the .pk3
// zip archives of Debian's openarena-data / openarena-081-maps), lists the maps, unpacks a
// map and the images its surfaces name into a cache folder, and loads it through OSG's bsp
// plugin in metres.
//
//   osgCamCtl::OpenArenaLevel arena;                 // data and cache from the defaults
//   for (const std::string& name : arena.mapNames()) ...
//   osg::ref_ptr<osg::MatrixTransform> level = arena.load("oa_dm1");
//
// Data folder: the constructor argument, else $CAMCTL_OPENARENA_DIR, else
// /usr/share/games/openarena/baseoa. Cache folder: the constructor argument, else
// $CAMCTL_CACHE_DIR, else $XDG_CACHE_HOME/camctl/openarena, else ~/.cache/camctl/openarena.
// Every failure (no data, unknown map, a missing or corrupt archive, cache not writable,
// unreadable .bsp) throws camctl::Error naming the input. The archives are read with libzip.
#include <filesystem>
#include <string>
#include <vector>

#include <osg/MatrixTransform>
#include <osg/ref_ptr>

namespace osgCamCtl {

class OpenArenaLevel {
 public:
  // Quake units are taken as inches, the usual reading of id Tech 3 maps (a player is
  // 56 units = 1.42 m tall): 1 unit = 0.0254 m.
  static constexpr double kMetresPerUnit = 0.0254;

  // Empty paths pick the defaults above. Reads the archives' listings; throws camctl::Error
  // if the data folder is missing, holds no .pk3 or one that is not a zip archive.
  explicit OpenArenaLevel(std::filesystem::path cacheDir = {}, std::filesystem::path dataDir = {});

  static std::filesystem::path defaultDataDir();
  static std::filesystem::path defaultCacheDir();

  const std::filesystem::path& dataDir() const { return _dataDir; }
  const std::filesystem::path& cacheDir() const { return _cacheDir; }

  // Names of the maps (maps/NAME.bsp in any .pk3), sorted.
  std::vector<std::string> mapNames() const;
  bool hasMap(const std::string& name) const;

  struct Unpacked {
    std::filesystem::path root;  // a baseoa-like folder: textures/, gfx/, env/, models/, maps/
    std::filesystem::path bsp;   // root/maps/NAME.bsp
    bool extracted = false;      // false: everything came from the cache
  };

  // Unpacks the map's .bsp and, once per data folder, the images of all archives (about
  // 200 MB, a couple of seconds) into the cache; later calls reuse them. Each step unpacks
  // into a temporary folder and renames it into place, so an interrupted run leaves no
  // half-written cache and concurrent runs are safe.
  Unpacked unpack(const std::string& name) const;

  // What load() draws: Quake 3's surfaces (BspRenderFilter: no clip, trigger or untextured
  // boxes; skies and shader-script surfaces with their images), or every face as OSG's bsp
  // plugin draws it (only BspRepair's mends; to compare with).
  enum class Surfaces { AsQuake, AsPlugin };

  // unpack(), then reads the .bsp with its textures. The result is a MatrixTransform whose
  // coordinates are Quake's times kMetresPerUnit (right-handed, z up), named after the map.
  osg::ref_ptr<osg::MatrixTransform> load(const std::string& name,
                                          Surfaces surfaces = Surfaces::AsQuake) const;

 private:
  struct Archive {
    std::filesystem::path path;
    bool hasImages = false;  // holds members in one of the image folders
  };
  struct MapEntry {
    std::string name;
    std::size_t archive;  // index into _archives of the archive that provides it
    std::string entry;    // its member name in that archive
  };

  const MapEntry& find(const std::string& name) const;

  std::filesystem::path _dataDir;
  std::filesystem::path _cacheDir;
  std::vector<Archive> _archives;  // in Quake's search order: later ones override
  std::vector<MapEntry> _maps;     // sorted by name
  std::string _sourceId;           // identifies the archive set (names, sizes, times)
};

}  // namespace osgCamCtl
