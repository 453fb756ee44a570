#pragma once
// Loads the models named on the command line into one group, the way osgviewer does (any
// format an osgDB plugin reads, found through osgDB's data file path), but checks each
// step so that a missing file, an unknown format and an unreadable file each get their
// own message instead of osgDB's silent null. Quake 3 levels (.bsp) are mended with
// osgCamCtl::BspRepair, in the plugin's coordinates (y negated, unlike OpenArenaLevel::load).
#include <string>
#include <vector>

#include <osg/Group>
#include <osg/ref_ptr>

namespace camctl::view {

class SceneLoader {
 public:
  // Throws camctl::Error("cannot read model 'NAME': WHY") for the first model that fails.
  static osg::ref_ptr<osg::Group> load(const std::vector<std::string>& files);
  static osg::ref_ptr<osg::Node> loadOne(const std::string& file);
};

}  // namespace camctl::view
