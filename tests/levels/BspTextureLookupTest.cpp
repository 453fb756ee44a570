// BspTextureLookup: a real OpenArena level read through OSG's bsp plugin finds its textures
// from the level's root whatever the extension, osgDB's "file not found" lines for the
// .tga look-ups are gone, names without any image are reported once, and other messages
// (a damaged image) still reach the notify handler.
#include <gtest/gtest.h>

#include <osg/NodeVisitor>
#include <osg/Notify>
#include <osg/Texture2D>
#include <osgDB/ReadFile>

#include <algorithm>
#include <fstream>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "OpenArenaTestSupport.h"
#include "osgCamCtl/levels/BspTextureLookup.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

namespace {

using namespace openarena_test;
using osgCamCtl::BspTextureLookup;
using osgCamCtl::OpenArenaLevel;

// Collects every message while installed.
class RecordingNotify : public osg::NotifyHandler {
 public:
  void notify(osg::NotifySeverity, const char* message) override {
    std::lock_guard<std::mutex> lock(_mutex);
    _messages.emplace_back(message);
  }
  std::vector<std::string> matching(const std::string& text) const {
    std::lock_guard<std::mutex> lock(_mutex);
    std::vector<std::string> found;
    for (const std::string& m : _messages)
      if (m.find(text) != std::string::npos) found.push_back(m);
    return found;
  }

 private:
  mutable std::mutex _mutex;
  std::vector<std::string> _messages;
};

class ScopedNotify {
 public:
  explicit ScopedNotify(osg::NotifyHandler* handler) : _previous(osg::getNotifyHandler()) {
    osg::setNotifyHandler(handler);
  }
  ~ScopedNotify() { osg::setNotifyHandler(_previous.get()); }

 private:
  osg::ref_ptr<osg::NotifyHandler> _previous;
};

// The distinct images the level's textures hold.
std::set<std::string> textureImages(osg::Node& node) {
  struct Collect : osg::NodeVisitor {
    Collect() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
    void apply(osg::Node& n) override {
      look(n.getStateSet());
      traverse(n);
    }
    void apply(osg::Drawable& d) override { look(d.getStateSet()); }
    void look(const osg::StateSet* state) {
      if (!state) return;
      for (unsigned unit = 0; unit < state->getTextureAttributeList().size(); ++unit)
        if (auto* t = dynamic_cast<const osg::Texture2D*>(
                state->getTextureAttribute(unit, osg::StateAttribute::TEXTURE)))
          if (t->getImage()) images.insert(t->getImage()->getFileName());
    }
    std::set<std::string> images;
  } collect;
  node.accept(collect);
  return collect.images;
}

struct LevelRead {
  osg::ref_ptr<osg::Node> node;
  std::vector<std::string> missing;
  std::string summary;
};

LevelRead readWithLookup(const fs::path& bsp) {
  LevelRead read;
  BspTextureLookup lookup(bsp);
  read.node = osgDB::readRefNodeFile(bsp.string());
  read.missing = lookup.missing();
  read.summary = lookup.missingSummary();
  return read;
}

TEST(BspTextureLookup, LevelRootIsAboveMaps) {
  EXPECT_EQ(BspTextureLookup::levelRoot("/data/cache/maps/oa_dm1.bsp"), fs::path("/data/cache"));
  EXPECT_EQ(BspTextureLookup::levelRoot("/data/cache/MAPS/oa_dm1.bsp"), fs::path("/data/cache"));
  EXPECT_EQ(BspTextureLookup::levelRoot("/data/levels/oa_dm1.bsp"), fs::path("/data/levels"));
}

TEST(BspTextureLookup, FindsJpgTexturesWithoutNotFoundLines) {
  REQUIRE_OPENARENA_DATA();
  TempFolder cache;
  const fs::path bsp = OpenArenaLevel(cache.path(), kPackageData).unpack("oa_dm1").bsp;

  osg::ref_ptr<RecordingNotify> notify = new RecordingNotify;
  LevelRead read;
  {
    ScopedNotify scoped(notify.get());
    read = readWithLookup(bsp);
  }
  ASSERT_TRUE(read.node);
  // Without the look-up the plugin finds no image from an absolute path (no data path) and
  // fails on every .tga first; with it most textures are there.
  const std::set<std::string> images = textureImages(*read.node);
  EXPECT_GE(images.size(), 20u);
  EXPECT_TRUE(std::any_of(images.begin(), images.end(),
                          [](const std::string& f) { return f.ends_with(".jpg"); }));
  EXPECT_TRUE(notify->matching("file not found").empty()) << notify->matching("file not found")[0];
  // Shader-script surfaces have no image of their own; they are reported, once.
  EXPECT_FALSE(read.missing.empty());
  EXPECT_NE(std::find(read.missing.begin(), read.missing.end(), "textures/common/portal"),
            read.missing.end());
  EXPECT_NE(read.summary.find("have no image file"), std::string::npos) << read.summary;
  for (const std::string& name : read.missing)
    for (const char* extension : BspTextureLookup::kExtensions)
      EXPECT_FALSE(fs::exists(fs::path(bsp).parent_path().parent_path() / (name + extension)))
          << name;
}

TEST(BspTextureLookup, OtherErrorsStillShowAndEverythingIsRestored) {
  REQUIRE_OPENARENA_DATA();
  TempFolder cache, level;
  const fs::path bsp = OpenArenaLevel(cache.path(), kPackageData).unpack("oa_dm1").bsp;
  // A level root of its own: the map and one damaged texture it names.
  fs::create_directories(level.path() / "maps");
  fs::create_directories(level.path() / "textures/gothic_block");
  fs::copy_file(bsp, level.path() / "maps/oa_dm1.bsp");
  std::ofstream(level.path() / "textures/gothic_block/blocks10.jpg") << "not a jpeg";

  const osgDB::FilePathList pathsBefore = osgDB::Registry::instance()->getDataFilePathList();
  osg::ref_ptr<RecordingNotify> notify = new RecordingNotify;
  {
    ScopedNotify scoped(notify.get());
    const LevelRead read = readWithLookup(level.path() / "maps/oa_dm1.bsp");
    ASSERT_TRUE(read.node);
    EXPECT_EQ(
        std::count(read.missing.begin(), read.missing.end(), "textures/gothic_block/blocks10"), 0);
    EXPECT_TRUE(notify->matching("file not found").empty());
    EXPECT_FALSE(notify->matching("blocks10").empty());  // the damaged one is named
    EXPECT_EQ(osg::getNotifyHandler(), notify.get());    // restored after the read
  }
  EXPECT_EQ(osgDB::Registry::instance()->getDataFilePathList(), pathsBefore);
  EXPECT_FALSE(osgDB::Registry::instance()->getReadFileCallback());
}

}  // namespace
