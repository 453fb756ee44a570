// camctl-openarena: OpenArena (Quake 3) maps as camctl scenes.
//
//   camctl-openarena list                          map names, one a line
//   camctl-openarena unpack MAP [--cache DIR]      unpacks MAP, prints the .bsp's path
//   camctl-openarena export MAP OUT [--cache DIR]  writes the level in metres (e.g. OUT.osgb)
//   camctl-openarena shot MAP [--cache DIR]        prints START END FOCUS of a game shot
//
// Errors: one line on stderr, exit 2.
#include <sys/stat.h>
#include <unistd.h>

#include <osg/Notify>
#include <osgDB/Registry>
#include <osgDB/WriteFile>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "camctl/AtomicOutput.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "osgCamCtl/levels/BspLevelGeometry.h"
#include "osgCamCtl/levels/BspLevelShot.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

namespace fs = std::filesystem;

namespace {

// Writes `node` to `out` through camctl::AtomicOutput (its temporary keeps the extension,
// so osgDB picks the same writer): an interrupted export leaves no half-written file.
void writeAtomically(const osg::Node& node, const fs::path& out) {
  const std::string ext = out.extension().string();
  if (ext.size() < 2 || !osgDB::Registry::instance()->getReaderWriterForExtension(ext.substr(1)))
    throw camctl::Error("cannot write '" + out.string() + "': no OSG writer for the extension '" +
                        ext + "'");
  camctl::AtomicOutput output(out);
  // Embedded images make the file self-contained (readable without the cache).
  osg::ref_ptr<osgDB::Options> options = new osgDB::Options("WriteImageHint=IncludeData");
  if (!osgDB::writeNodeFile(node, output.temporary().string(), options.get()))
    output.fail("the OSG writer failed");
  output.commit();
}

std::string point(const Eigen::Vector3f& p) {
  char text[96];
  std::snprintf(text, sizeof(text), "%.3f,%.3f,%.3f", p.x(), p.y(), p.z());
  return text;
}

// BspLevelShot in the bsp plugin's frame: the values of camctl-view's --transition.
void printShot(const osgCamCtl::OpenArenaLevel& arena, const std::string& map) {
  const osgCamCtl::BspLevelGeometry level =
      osgCamCtl::BspLevelGeometry::read(arena.unpack(map).bsp, {.dataDir = arena.dataDir()});
  const camctl::CollisionScene occluders(level.occluders());
  const std::optional<osgCamCtl::BspLevelShot> shot =
      osgCamCtl::BspLevelShot::choose(level, occluders);
  if (!shot)
    throw camctl::Error("map '" + map +
                        "' has no shot: fewer than two spawn points apart, or none sees an item");
  std::cout << point(shot->start) << ' ' << point(shot->end) << ' ' << point(shot->focus) << '\n';
}

int runCommand(int argc, char** argv) {
  std::vector<std::string> positional;
  std::string cache;
  camctl::cli::CliApp app("camctl-openarena",
                          "OpenArena (Quake 3) maps as camctl scenes. Data folder: "
                          "$CAMCTL_OPENARENA_DIR or /usr/share/games/openarena/baseoa.");
  app.footer("cache: --cache DIR, $CAMCTL_CACHE_DIR or $XDG_CACHE_HOME/camctl/openarena");
  camctl::cli::CliApp::addText(app, "--cache", cache, "the cache folder (also after COMMAND)")
      ->type_name("DIR");
  const std::vector<std::pair<const char*, const char*>> commands = {
      {"list", "prints the names of the maps in the OpenArena data folder"},
      {"unpack",
       "unpack MAP: unpacks MAP and the game's images into the cache, prints the .bsp's path; "
       "its textures are found with OSG_FILE_PATH set to the folder above maps/"},
      {"export",
       "export MAP OUT.osgb: writes MAP in metres (Quake units as inches) with its "
       "images embedded"},
      {"shot",
       "shot MAP: prints START END FOCUS (x,y,z in metres, the .bsp as camctl-view loads it) "
       "of a game camera's transition: from the first spawn point to the farthest one that "
       "sees an item or another spawn point, looking at it"}};
  for (const auto& [name, description] : commands) {
    CLI::App* command = app.add_subcommand(name, description);
    camctl::cli::CliApp::applyConventions(*command);
    command->fallthrough();  // --cache, -h/--help
    command->add_option("ARGS", positional, "MAP, OUT");
  }
  app.parseOnly(argc, argv);
  if (app.helpRequested()) {
    std::cout << app.help();
    return 0;
  }
  const std::vector<CLI::App*> given = app.get_subcommands();
  if (given.empty()) {
    for (const std::string& argument : app.remaining())
      if (!argument.starts_with("-"))
        throw camctl::Error("unknown command '" + argument +
                            "': list, unpack, export or shot (see --help)");
    app.rejectExtras();
    throw camctl::Error("missing command: list, unpack, export or shot (see --help)");
  }
  app.rejectExtras();
  const std::string command = given.front()->get_name();
  positional.insert(positional.begin(), command);
  auto expect = [&](std::size_t count, const char* form) {
    if (positional.size() != count)
      throw camctl::Error(std::string("usage: camctl-openarena ") + form);
  };

  if (command == "list") {
    expect(1, "list");
    const osgCamCtl::OpenArenaLevel arena(cache);
    for (const std::string& name : arena.mapNames()) std::cout << name << '\n';
  } else if (command == "unpack") {
    expect(2, "unpack MAP [--cache DIR]");
    const osgCamCtl::OpenArenaLevel arena(cache);
    std::cout << arena.unpack(positional[1]).bsp.string() << '\n';
  } else if (command == "export") {
    expect(3, "export MAP OUT.osgb [--cache DIR]");
    const osgCamCtl::OpenArenaLevel arena(cache);
    writeAtomically(*arena.load(positional[1]), positional[2]);
  } else if (command == "shot") {
    expect(2, "shot MAP [--cache DIR]");
    printShot(osgCamCtl::OpenArenaLevel(cache), positional[1]);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The bsp plugin reports every surface whose shader has no image file of the same name
  // (effects, clip brushes); keep that quiet unless asked for with OSG_NOTIFY_LEVEL.
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::FATAL);
  return camctl::cli::runTool("camctl-openarena", [&] { return runCommand(argc, argv); });
}
