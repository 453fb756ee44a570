// camctl-make-scenes OUTDIR: writes the five sample scenes (town, arena, house, woodland,
// valley) as OSG ascii files OUTDIR/<name>.osgt. The output is a pure function of the
// code: byte-identical on every run, which tests/tools/make-scenes checks against media/scenes.
// Exit status: 0 on success, 2 on bad usage or an unwritable OUTDIR.
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include <osgDB/Options>
#include <osgDB/ReaderWriter>
#include <osgDB/Registry>

#include "Scenes.h"
#include "camctl/Error.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "common/OutputFiles.h"
#include "osgCamCtl/SceneCollision.h"

namespace fs = std::filesystem;

namespace {

struct Scene {
  const char* name;
  osg::ref_ptr<osg::Group> (*build)();
};

constexpr Scene kScenes[] = {
    {"town", camctl::scenes::buildTown},     {"arena", camctl::scenes::buildArena},
    {"house", camctl::scenes::buildHouse},   {"woodland", camctl::scenes::buildWoodland},
    {"valley", camctl::scenes::buildValley},
};

// The scene as .osgt text, through the osg2 plugin's stream interface (no file system).
std::string toOsgt(const osg::Node& node) {
  osgDB::ReaderWriter* writer = osgDB::Registry::instance()->getReaderWriterForExtension("osgt");
  if (!writer) throw camctl::Error("the OpenSceneGraph osgt writer (osgdb_osg plugin) is missing");
  // With a stream instead of a file name the plugin cannot see the extension, so the
  // ascii format is asked for the way its own file path does.
  osg::ref_ptr<osgDB::Options> options = new osgDB::Options;
  options->setPluginStringData("fileType", "Ascii");
  std::ostringstream text;
  const osgDB::ReaderWriter::WriteResult result = writer->writeNode(node, text, options.get());
  if (!result.success())
    throw camctl::Error(std::string("cannot serialize scene '") + node.getName() +
                        "': " + result.message());
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("camctl-make-scenes", [&]() {
    std::string outDirName;
    camctl::cli::CliApp app("camctl-make-scenes",
                            "Writes the five sample scenes of media/scenes as OSG ascii files "
                            "OUTDIR/{town,arena,house,woodland,valley}.osgt.");
    app.add_option("OUTDIR", outDirName, "the folder to write them to (created if missing)");
    if (!app.parseOrPrintHelp(argc, argv)) return 0;
    if (!app.count("OUTDIR"))
      throw camctl::Error("no OUTDIR given (usage: camctl-make-scenes OUTDIR, see --help)");
    const fs::path outDir = outDirName;
    camctl::cli::makeOutputDirectory(outDir);
    for (const Scene& scene : kScenes) {
      const osg::ref_ptr<osg::Group> root = scene.build();
      const std::string text = toOsgt(*root);
      const fs::path path = outDir / (std::string(scene.name) + ".osgt");
      camctl::cli::writeFileAtomically(path, text);
      const std::size_t triangles = osgCamCtl::SceneCollision::triangles(*root).triangleCount();
      std::cout << path.string() << ": " << triangles << " triangles, " << text.size()
                << " bytes\n";
    }
    return 0;
  });
}
