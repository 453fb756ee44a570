// The osgDB side of RoadmapNode: the osgdb_camroadmap ReaderWriter (.camroadmap files and
// streams, bad files as ReadResult errors) and the RoadmapNode serializer of
// osgdb_serializers_osgcamctl (.osgt/.osgb scenes keeping the file reference, the
// visualization settings and optionally the embedded roadmap), both loaded from the build
// tree's plugin folder.
#include <unistd.h>

#include <gtest/gtest.h>

#include <osgDB/ReadFile>
#include <osgDB/Registry>
#include <osgDB/WriteFile>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "../nodes/planning/RoadmapScenes.h"
#include "SerializerTest.h"
#include "TestFiles.h"
#include "camctl/planning/RoadmapFile.h"
#include "osgCamCtl/RoadmapNode.h"

namespace fs = std::filesystem;
using camctl_test::listing;
using osgCamCtl::RoadmapNode;

namespace {

const std::shared_ptr<const camctl::Roadmap>& roomRoadmap() {
  static const std::shared_ptr<const camctl::Roadmap> roadmap = [] {
    osg::ref_ptr<osg::Node> scene = roadmap_test::twoRooms();
    camctl::RoadmapSettings settings = roadmap_test::coarse();
    settings.cellSize = 0.8f;
    return RoadmapNode::build(*scene, settings)->getRoadmap();
  }();
  return roadmap;
}

std::vector<char> readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& file, const std::vector<char>& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

class RoadmapPlugin : public ::testing::Test {
 protected:
  void SetUp() override {
    camctl_test::useBuildPlugins();
    char name[] = "/tmp/camctl_roadmap_plugin_XXXXXX";
    ASSERT_NE(mkdtemp(name), nullptr);
    _dir = name;
  }
  void TearDown() override {
    std::error_code error;
    fs::remove_all(_dir, error);
  }
  osg::ref_ptr<RoadmapNode> node() const { return new RoadmapNode(roomRoadmap()); }
  osgDB::ReaderWriter* readerWriter() const {
    return osgDB::Registry::instance()->getReaderWriterForExtension("camroadmap");
  }
  fs::path _dir;
};

}  // namespace

TEST_F(RoadmapPlugin, ReadNodeFileAndWriteNodeFileRoundTrip) {
  ASSERT_NE(readerWriter(), nullptr) << "osgdb_camroadmap not found in " << CAMCTL_OSG_LIBRARY_DIR;
  const fs::path file = _dir / "rooms.camroadmap";
  ASSERT_TRUE(osgDB::writeNodeFile(*node(), file.string()));
  EXPECT_EQ(listing(_dir), std::vector<std::string>{"rooms.camroadmap"});  // no temporaries
  // The file is the core format.
  EXPECT_EQ(camctl::RoadmapFile::read(file), *roomRoadmap());

  osg::ref_ptr<osg::Node> read = osgDB::readRefNodeFile(file.string());
  auto* back = dynamic_cast<RoadmapNode*>(read.get());
  ASSERT_NE(back, nullptr);
  ASSERT_TRUE(back->getRoadmap());
  EXPECT_EQ(*back->getRoadmap(), *roomRoadmap());
  EXPECT_EQ(back->getRoadmap()->nodeCount(), roomRoadmap()->nodeCount());
  EXPECT_EQ(fs::path(back->getFileName()), file);
  EXPECT_EQ(back->getVisualization(), RoadmapNode::None);
  EXPECT_FALSE(back->getCollision());
}

TEST_F(RoadmapPlugin, StreamsRoundTrip) {
  osgDB::ReaderWriter* rw = readerWriter();
  ASSERT_NE(rw, nullptr);
  std::stringstream stream(std::ios::in | std::ios::out | std::ios::binary);
  EXPECT_TRUE(rw->writeNode(*node(), stream).success());
  EXPECT_EQ(stream.str().size(), camctl::RoadmapFile::encode(*roomRoadmap()).size());
  osgDB::ReaderWriter::ReadResult result = rw->readNode(stream);
  ASSERT_TRUE(result.validNode()) << result.message();
  auto* back = dynamic_cast<RoadmapNode*>(result.getNode());
  ASSERT_NE(back, nullptr);
  EXPECT_EQ(*back->getRoadmap(), *roomRoadmap());

  std::istringstream garbage("definitely not a roadmap");
  result = rw->readNode(garbage);
  EXPECT_FALSE(result.validNode());
  EXPECT_EQ(result.status(), osgDB::ReaderWriter::ReadResult::ERROR_IN_READING_FILE);
  EXPECT_NE(result.message().find("<stream>"), std::string::npos) << result.message();
}

TEST_F(RoadmapPlugin, BadFilesGiveReadErrorsNotCrashes) {
  ASSERT_NE(readerWriter(), nullptr);
  const fs::path good = _dir / "good.camroadmap";
  ASSERT_TRUE(osgDB::writeNodeFile(*node(), good.string()));
  const std::vector<char> bytes = readBytes(good);
  ASSERT_GT(bytes.size(), 100u);

  struct Case {
    const char* name;
    std::vector<char> bytes;
  };
  std::vector<Case> cases;
  cases.push_back({"truncated.camroadmap", {bytes.begin(), bytes.begin() + bytes.size() / 2}});
  cases.push_back({"header-only.camroadmap", {bytes.begin(), bytes.begin() + 10}});
  cases.push_back({"empty.camroadmap", {}});
  std::vector<char> flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x5a;
  cases.push_back({"corrupted.camroadmap", flipped});
  std::vector<char> foreign = bytes;
  foreign[0] = 'X';
  cases.push_back({"foreign.camroadmap", foreign});
  std::vector<char> version = bytes;
  version[8] = 99;  // the format version after the 8-byte magic
  cases.push_back({"version.camroadmap", version});

  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path file = _dir / c.name;
    writeBytes(file, c.bytes);
    osgDB::ReaderWriter::ReadResult result =
        osgDB::Registry::instance()->readNode(file.string(), nullptr);
    EXPECT_FALSE(result.validNode());
    EXPECT_EQ(result.status(), osgDB::ReaderWriter::ReadResult::ERROR_IN_READING_FILE);
    // camctl's message, naming the file.
    EXPECT_NE(result.message().find("roadmap file"), std::string::npos) << result.message();
    EXPECT_NE(result.message().find(c.name), std::string::npos) << result.message();
    EXPECT_FALSE(osgDB::readRefNodeFile(file.string()).valid());
  }
  EXPECT_FALSE(osgDB::readRefNodeFile((_dir / "missing.camroadmap").string()).valid());
}

TEST_F(RoadmapPlugin, WriteRefusesWhatIsNoRoadmapAndLeavesNoFile) {
  ASSERT_NE(readerWriter(), nullptr);
  const fs::path file = _dir / "x.camroadmap";
  osg::ref_ptr<osg::Group> group = new osg::Group;
  osgDB::ReaderWriter::WriteResult result = readerWriter()->writeNode(*group, file.string());
  EXPECT_FALSE(result.success());
  EXPECT_NE(result.message().find("not an osgCamCtl::RoadmapNode"), std::string::npos)
      << result.message();
  osg::ref_ptr<RoadmapNode> empty = new RoadmapNode;
  result = readerWriter()->writeNode(*empty, file.string());
  EXPECT_FALSE(result.success());
  EXPECT_NE(result.message().find("holds no roadmap"), std::string::npos) << result.message();
  EXPECT_FALSE(osgDB::writeNodeFile(*node(), (_dir / "no-such-folder" / "x.camroadmap").string()));
  EXPECT_TRUE(listing(_dir).empty());
}

TEST_F(RoadmapPlugin, OsgtSceneKeepsFileReferenceAndSettings) {
  ASSERT_NE(readerWriter(), nullptr);
  // A scene folder with the level, its roadmap saved separately, and the scene file
  // referencing it by a relative name.
  const fs::path folder = _dir / "level";
  fs::create_directories(folder);
  osg::ref_ptr<RoadmapNode> roadmap = node();
  roadmap->saveRoadmap(folder / "rooms.camroadmap");
  roadmap->setFileName("rooms.camroadmap");
  roadmap->setVisualization(RoadmapNode::Spheres | RoadmapNode::Edges);
  roadmap->setFocus({3.0f, 4.0f, 2.0f});
  roadmap->setSphereOpacity(0.5f);
  roadmap->setSphereStyle(RoadmapNode::Wireframe);
  roadmap->setHighlightedPath({{1.0f, 4.0f, 2.0f}, {6.0f, 4.0f, 1.5f}, {10.5f, 2.0f, 2.0f}});
  roadmap->setPathWidth(6.0f);
  roadmap->setPathColor({1.0f, 0.0f, 1.0f, 1.0f});
  roadmap->addChild(roadmap_test::oneBox());  // children are written by the Group wrapper
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->addChild(roadmap_test::twoRooms());
  root->addChild(roadmap);

  for (const char* name : {"scene.osgt", "scene.osgb"}) {
    SCOPED_TRACE(name);
    const fs::path sceneFile = folder / name;
    ASSERT_TRUE(osgDB::writeNodeFile(*root, sceneFile.string()));
    // The roadmap itself is not in the scene file, only its name.
    if (sceneFile.extension() == ".osgt") {
      const std::string text = camctl_test::readText(sceneFile);
      EXPECT_EQ(text.find("EmbeddedRoadmap"), std::string::npos);
      EXPECT_NE(text.find("FileName \"rooms.camroadmap\""), std::string::npos);
    }

    // Read from another working folder: the relative name resolves next to the scene.
    osg::ref_ptr<osg::Node> read = osgDB::readRefNodeFile(sceneFile.string());
    ASSERT_TRUE(read.valid());
    osg::Group* group = read->asGroup();
    ASSERT_TRUE(group && group->getNumChildren() == 2);
    auto* back = dynamic_cast<RoadmapNode*>(group->getChild(1));
    ASSERT_NE(back, nullptr) << "no osgCamCtl::RoadmapNode read back (plugin not found?)";
    EXPECT_EQ(back->getFileName(), "rooms.camroadmap");
    ASSERT_TRUE(back->getRoadmap());
    EXPECT_EQ(*back->getRoadmap(), *roomRoadmap());
    EXPECT_EQ(back->getVisualization(), unsigned(RoadmapNode::Spheres | RoadmapNode::Edges));
    ASSERT_TRUE(back->getFocus().has_value());
    EXPECT_EQ(*back->getFocus(), osg::Vec3(3.0f, 4.0f, 2.0f));
    EXPECT_FLOAT_EQ(back->getSphereOpacity(), 0.5f);
    EXPECT_EQ(back->getSphereStyle(), RoadmapNode::Wireframe);
    ASSERT_EQ(back->getHighlightedPath().size(), 3u);
    EXPECT_EQ(back->getHighlightedPath()[1], osg::Vec3(6.0f, 4.0f, 1.5f));
    EXPECT_FLOAT_EQ(back->getPathWidth(), 6.0f);
    EXPECT_EQ(back->getPathColor(), osg::Vec4(1.0f, 0.0f, 1.0f, 1.0f));
    EXPECT_FALSE(back->getEmbedRoadmap());
    EXPECT_EQ(back->getNumChildren(), 1u);
  }
}

TEST_F(RoadmapPlugin, DefaultsAreNotWrittenAndMissingFilesOnlyWarn) {
  ASSERT_NE(readerWriter(), nullptr);
  osg::ref_ptr<RoadmapNode> roadmap = new RoadmapNode;
  roadmap->setFileName("gone.camroadmap");
  const fs::path sceneFile = _dir / "scene.osgt";
  ASSERT_TRUE(osgDB::writeNodeFile(*roadmap, sceneFile.string()));
  const std::string text = camctl_test::readText(sceneFile);
  EXPECT_NE(text.find("osgCamCtl::RoadmapNode"), std::string::npos);
  EXPECT_NE(text.find("FileName \"gone.camroadmap\""), std::string::npos) << text;
  for (const char* defaulted : {"Visualization", "Focus", "SphereOpacity", "SphereStyle",
                                "HighlightedPath", "PathWidth", "PathColor", "EmbeddedRoadmap"})
    EXPECT_EQ(text.find(defaulted), std::string::npos) << defaulted;

  // The referenced file is missing: the node still loads, keeping the reference.
  const osg::NotifySeverity level = osg::getNotifyLevel();
  osg::setNotifyLevel(osg::FATAL);  // the expected warning
  osg::ref_ptr<osg::Node> read = osgDB::readRefNodeFile(sceneFile.string());
  osg::setNotifyLevel(level);
  auto* back = dynamic_cast<RoadmapNode*>(read.get());
  ASSERT_NE(back, nullptr);
  EXPECT_EQ(back->getFileName(), "gone.camroadmap");
  EXPECT_FALSE(back->getRoadmap());
}

TEST_F(RoadmapPlugin, EmbeddedRoadmapRoundTripsWithoutTheFile) {
  ASSERT_NE(readerWriter(), nullptr);
  osg::ref_ptr<RoadmapNode> roadmap = node();
  roadmap->setEmbedRoadmap(true);
  roadmap->setFileName("not-there.camroadmap");  // the embedded copy wins
  roadmap->setVisualization(RoadmapNode::Portals);
  for (const char* name : {"embedded.osgt", "embedded.osgb"}) {
    SCOPED_TRACE(name);
    const fs::path sceneFile = _dir / name;
    ASSERT_TRUE(osgDB::writeNodeFile(*roadmap, sceneFile.string()));
    osg::ref_ptr<osg::Node> read = osgDB::readRefNodeFile(sceneFile.string());
    auto* back = dynamic_cast<RoadmapNode*>(read.get());
    ASSERT_NE(back, nullptr);
    ASSERT_TRUE(back->getRoadmap());
    EXPECT_EQ(*back->getRoadmap(), *roomRoadmap());
    EXPECT_TRUE(back->getEmbedRoadmap());
    EXPECT_EQ(back->getFileName(), "not-there.camroadmap");
    EXPECT_EQ(back->getVisualization(), unsigned(RoadmapNode::Portals));
  }

  // A corrupted embedded roadmap: the scene loads, the node has no roadmap.
  const fs::path sceneFile = _dir / "embedded.osgt";
  std::string text = camctl_test::readText(sceneFile);
  const std::size_t at = text.find("EmbeddedRoadmap");
  ASSERT_NE(at, std::string::npos);
  const std::size_t digits = text.find_first_of("0123456789abcdef", text.find('{', at) + 40);
  text[digits] = text[digits] == '0' ? '1' : '0';
  std::ofstream(sceneFile, std::ios::trunc) << text;
  const osg::NotifySeverity level = osg::getNotifyLevel();
  osg::setNotifyLevel(osg::FATAL);
  osg::ref_ptr<osg::Node> read = osgDB::readRefNodeFile(sceneFile.string());
  osg::setNotifyLevel(level);
  auto* back = dynamic_cast<RoadmapNode*>(read.get());
  ASSERT_NE(back, nullptr);
  EXPECT_FALSE(back->getRoadmap());
}
