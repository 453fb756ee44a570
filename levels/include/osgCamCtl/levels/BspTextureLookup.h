#pragma once
// The textures of a Quake 3 level for OSG's bsp plugin, for one read of the .bsp.
// The plugin (Q3BSPReader::loadTextures) asks osgDB for "NAME.tga", then "NAME.jpg", with no
// Options, so:
//  - it finds images only on the Registry's data file path: the level's root (the folder
//    that holds maps/, textures/, models/, ...) goes at its front for the read;
//  - most OpenArena textures are .jpg, so the .tga look-up fails first and osgDB prints
//    "Error reading file ….tga: file not found" for each: the name is resolved to the
//    extension that exists before osgDB looks (.tga, .jpg, .png), so nothing fails;
//  - names that are shader-script surfaces (textures/sfx/flame1side, common/portal, ...)
//    or really missing have no image under any extension. osgDB's two lines for each are
//    held back and reported once, as missing(), for the caller to word in one line;
//    every other message (a damaged image, say) still reaches the notify handler.
// Reads through this class are serialized; other threads reading through osgDB at that
// moment would see the extra path entry and the callbacks (they pass everything through).
//
//   BspTextureLookup lookup(bspPath);       // for the duration of the read
//   osg::ref_ptr<osg::Node> level = osgDB::readRefNodeFile(bspPath);
//   lookup.missing();                       // names without any image, sorted
#include <filesystem>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <osg/Notify>
#include <osg/ref_ptr>
#include <osgDB/Callbacks>

namespace osgCamCtl {

class BspTextureLookup {
 public:
  // `bsp`: the level file; its root is the parent of its maps/ folder (else its folder).
  explicit BspTextureLookup(const std::filesystem::path& bsp);
  ~BspTextureLookup();
  BspTextureLookup(const BspTextureLookup&) = delete;
  BspTextureLookup& operator=(const BspTextureLookup&) = delete;

  static std::filesystem::path levelRoot(const std::filesystem::path& bsp);
  const std::filesystem::path& root() const { return _root; }

  // The texture names (without extension) the plugin asked for that exist as no image.
  std::vector<std::string> missing() const;
  // "N textures of the level have no image file (a, b, c, ...)" or "" when none are missing.
  std::string missingSummary(std::size_t maxNames = 6) const;

  // Extensions tried for a name, in Quake 3's order.
  static constexpr const char* kExtensions[] = {".tga", ".jpg", ".png"};

 private:
  class ImageCallback;
  class QuietNotify;

  static std::mutex& mutex();

  std::lock_guard<std::mutex> _lock;
  std::filesystem::path _root;
  std::string _pathEntry;
  osg::ref_ptr<ImageCallback> _callback;
  osg::ref_ptr<osgDB::ReadFileCallback> _previousCallback;
  osg::ref_ptr<QuietNotify> _notify;
  osg::ref_ptr<osg::NotifyHandler> _previousNotify;
};

}  // namespace osgCamCtl
