#include "common/SceneLoader.h"

#include <osg/Notify>
#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/ReaderWriter>
#include <osgDB/Registry>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "camctl/Error.h"
#include "osgCamCtl/levels/BspFile.h"
#include "osgCamCtl/levels/BspLevelGeometry.h"
#include "osgCamCtl/levels/BspRenderFilter.h"
#include "osgCamCtl/levels/BspRepair.h"
#include "osgCamCtl/levels/BspTextureLookup.h"

namespace camctl::view {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& why) {
  throw camctl::Error("cannot read model '" + file + "': " + why);
}

}  // namespace

osg::ref_ptr<osg::Node> SceneLoader::loadOne(const std::string& file) {
  const std::string found = osgDB::findDataFile(file);
  if (found.empty()) fail(file, "file not found");
  std::error_code error;
  if (std::filesystem::is_directory(found, error)) fail(file, "is a directory");
  if (!std::ifstream(found, std::ios::binary)) fail(file, std::strerror(errno));

  const std::string extension = osgDB::getLowerCaseFileExtension(found);
  if (extension.empty()) fail(file, "no file extension to tell its format by");
  // Loads the plugin for the extension if there is one; null means no plugin claims it.
  if (!osgDB::Registry::instance()->getReaderWriterForExtension(extension))
    fail(file, "no osgDB plugin reads '." + extension + "' files");

  // OSG's bsp plugin trusts the file's lump directory: a damaged level is refused first.
  // Its textures are found from the level's root, by the extension that exists.
  std::optional<osgCamCtl::BspTextureLookup> textures;
  if (extension == "bsp") {
    if (const std::optional<std::string> why = osgCamCtl::BspFile::problem(found)) fail(file, *why);
    textures.emplace(found);
  }
  osgDB::ReaderWriter::ReadResult result =
      osgDB::Registry::instance()->readNode(found, osgDB::Registry::instance()->getOptions());
  std::string missing;
  if (textures) {
    missing = textures->missingSummary();
    textures.reset();
  }
  if (!result.validNode()) {
    std::string why = "not a valid '." + extension + "' file";
    if (!result.message().empty()) why += " (" + result.message() + ")";
    fail(file, why);
  }
  osg::ref_ptr<osg::Node> node = result.getNode();
  osgCamCtl::BspRepair::applyIfBsp(found, *node);  // curved surfaces, lighting
  // What Quake 3 does not draw (clip, trigger, nodraw, untextured faces) is hidden; skies
  // and shader-script surfaces get their images.
  // Faces left with no image at all are the one thing worth a line (a missing texture).
  if (extension == "bsp") {
    const osgCamCtl::BspRenderFilter::Report drawn =
        osgCamCtl::BspRenderFilter::apply(*node, osgCamCtl::BspLevelGeometry::read(found));
    if (drawn.untextured > 0 && !missing.empty())
      OSG_WARN << "warning: level '" << file << "': " << drawn.untextured
               << " faces are not drawn: " << missing << std::endl;
  }
  // Some readers return an empty group for text they do not understand; an empty model
  // would only give a picture of the background and a meaningless home position.
  if (!node->getBound().valid()) fail(file, "contains nothing to draw");
  return node;
}

osg::ref_ptr<osg::Group> SceneLoader::load(const std::vector<std::string>& files) {
  osg::ref_ptr<osg::Group> scene = new osg::Group;
  for (const std::string& file : files) scene->addChild(loadOne(file));
  return scene;
}

}  // namespace camctl::view
