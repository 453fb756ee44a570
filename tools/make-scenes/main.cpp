// camctl-make-scenes OUTDIR: writes the five sample scenes (town, arena, house, woodland,
// valley) as OSG ascii files OUTDIR/<name>.osgt. The output is a pure function of the
// code: byte-identical on every run, which tests/scenes checks against media/scenes.
// Exit status: 0 on success, 2 on bad usage or an unwritable OUTDIR.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <system_error>

#include <osgDB/Options>
#include <osgDB/ReaderWriter>
#include <osgDB/Registry>

#include "Scenes.h"
#include "camctl/Error.h"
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

std::string cannotWrite(const fs::path& path, const std::string& why) {
  return std::string("cannot write '") + path.string() + "': " + why;
}

// Writes `text` to `path` through a temporary file and a rename, so that an interrupted
// or failed write leaves no half-written scene behind.
void writeFile(const fs::path& path, const std::string& text) {
  fs::path temporary = path;
  temporary += ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw camctl::Error(cannotWrite(path, std::strerror(errno)));
    out << text;
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw camctl::Error(cannotWrite(path, "write failed"));
    }
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw camctl::Error(cannotWrite(path, ec.message()));
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: camctl-make-scenes OUTDIR  (writes OUTDIR/{town,arena,house,woodland,"
                 "valley}.osgt)\n";
    return 2;
  }
  const fs::path outDir = argv[1];
  try {
    std::error_code ec;
    fs::create_directories(outDir, ec);
    if (ec || !fs::is_directory(outDir))
      throw camctl::Error(std::string("cannot use output directory '") + outDir.string() +
                          "': " + (ec ? ec.message() : std::string("not a directory")));
    for (const Scene& scene : kScenes) {
      const osg::ref_ptr<osg::Group> root = scene.build();
      const std::string text = toOsgt(*root);
      const fs::path path = outDir / (std::string(scene.name) + ".osgt");
      writeFile(path, text);
      const std::size_t triangles = osgCamCtl::SceneCollision::triangles(*root).triangleCount();
      std::cout << path.string() << ": " << triangles << " triangles, " << text.size()
                << " bytes\n";
    }
  } catch (const camctl::Error& error) {
    std::cerr << "camctl-make-scenes: " << error.what() << "\n";
    return 2;
  }
  return 0;
}
