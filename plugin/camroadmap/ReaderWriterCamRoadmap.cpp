// osgdb_camroadmap: the osgDB ReaderWriter of roadmap files (.camroadmap, thesis ch. 3
// §2.1; format: camctl/planning/RoadmapFile.h).
//   osgDB::readNodeFile("level.camroadmap")        → an osgCamCtl::RoadmapNode whose
//                                                    fileName() is the file found
//   osgDB::writeNodeFile(*roadmapNode, "x.camroadmap") → the node's roadmap (atomic write)
// and the stream variants (readNode(std::istream&), writeNode(..., std::ostream&)). A bad
// file (missing, truncated, corrupted, wrong version) gives a ReadResult error carrying
// camctl::RoadmapFile's message; nothing throws through osgDB.
#include <osgCamCtl/RoadmapNode.h>
#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/ReaderWriter>
#include <osgDB/Registry>

#include <cstdint>
#include <iterator>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "camctl/Error.h"
#include "camctl/planning/RoadmapFile.h"

namespace {

using osgCamCtl::RoadmapNode;

// Roadmap files are small (MBs); a stream larger than this is not one of them.
constexpr std::size_t kMaxStreamBytes = std::size_t{1} << 31;

class ReaderWriterCamRoadmap : public osgDB::ReaderWriter {
 public:
  ReaderWriterCamRoadmap() {
    supportsExtension("camroadmap", "camctl visibility-aware roadmap (osgCamCtl::RoadmapNode)");
  }

  const char* className() const override { return "camctl roadmap reader/writer"; }

  ReadResult readObject(const std::string& file, const Options* options) const override {
    return readNode(file, options);
  }
  ReadResult readObject(std::istream& in, const Options* options) const override {
    return readNode(in, options);
  }

  ReadResult readNode(const std::string& file, const Options* options) const override {
    if (!acceptsExtension(osgDB::getLowerCaseFileExtension(file)))
      return ReadResult::FILE_NOT_HANDLED;
    const std::string found = osgDB::findDataFile(file, options);
    if (found.empty()) return ReadResult::FILE_NOT_FOUND;
    try {
      osg::ref_ptr<RoadmapNode> node = new RoadmapNode;
      node->loadRoadmap(found);
      return node.release();
    } catch (const camctl::Error& error) {
      return ReadResult(error.what());
    } catch (const std::exception& error) {
      return ReadResult(
          std::string("roadmap file '").append(found).append("': ").append(error.what()));
    }
  }

  ReadResult readNode(std::istream& in, const Options*) const override {
    try {
      std::vector<std::uint8_t> bytes;
      char buffer[65536];
      while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        bytes.insert(bytes.end(), buffer, buffer + in.gcount());
        if (bytes.size() > kMaxStreamBytes)
          return ReadResult("roadmap stream: larger than any roadmap file");
      }
      auto roadmap =
          std::make_shared<const camctl::Roadmap>(camctl::RoadmapFile::decode(bytes, "<stream>"));
      return new RoadmapNode(std::move(roadmap));
    } catch (const camctl::Error& error) {
      return ReadResult(error.what());
    } catch (const std::exception& error) {
      return ReadResult(std::string("roadmap stream: ").append(error.what()));
    }
  }

  WriteResult writeObject(const osg::Object& object, const std::string& file,
                          const Options* options) const override {
    const auto* node = dynamic_cast<const osg::Node*>(&object);
    if (!node) return WriteResult::FILE_NOT_HANDLED;
    return writeNode(*node, file, options);
  }
  WriteResult writeObject(const osg::Object& object, std::ostream& out,
                          const Options* options) const override {
    const auto* node = dynamic_cast<const osg::Node*>(&object);
    if (!node) return WriteResult::FILE_NOT_HANDLED;
    return writeNode(*node, out, options);
  }

  WriteResult writeNode(const osg::Node& node, const std::string& file,
                        const Options*) const override {
    if (!acceptsExtension(osgDB::getLowerCaseFileExtension(file)))
      return WriteResult::FILE_NOT_HANDLED;
    const camctl::Roadmap* roadmap = roadmapOf(node);
    if (!roadmap)
      return WriteResult(std::string("cannot write roadmap file '")
                             .append(file)
                             .append("': ")
                             .append(whyNot(node)));
    try {
      camctl::RoadmapFile::write(file, *roadmap);  // temporary file + rename
      return WriteResult::FILE_SAVED;
    } catch (const std::exception& error) {
      return WriteResult(error.what());
    }
  }

  WriteResult writeNode(const osg::Node& node, std::ostream& out, const Options*) const override {
    const camctl::Roadmap* roadmap = roadmapOf(node);
    if (!roadmap)
      return WriteResult(std::string("cannot write roadmap stream: ").append(whyNot(node)));
    try {
      const std::vector<std::uint8_t> bytes = camctl::RoadmapFile::encode(*roadmap);
      out.write(reinterpret_cast<const char*>(bytes.data()),
                static_cast<std::streamsize>(bytes.size()));
      if (!out) return WriteResult("cannot write roadmap stream: the stream failed");
      return WriteResult::FILE_SAVED;
    } catch (const std::exception& error) {
      return WriteResult(error.what());
    }
  }

 private:
  static const camctl::Roadmap* roadmapOf(const osg::Node& node) {
    const auto* roadmapNode = dynamic_cast<const RoadmapNode*>(&node);
    return roadmapNode ? roadmapNode->getRoadmap().get() : nullptr;
  }
  static std::string whyNot(const osg::Node& node) {
    return dynamic_cast<const RoadmapNode*>(&node)
               ? "the RoadmapNode holds no roadmap"
               : std::string("a ")
                     .append(node.libraryName())
                     .append("::")
                     .append(node.className())
                     .append(" is not an osgCamCtl::RoadmapNode");
  }
};

}  // namespace

REGISTER_OSGPLUGIN(camroadmap, ReaderWriterCamRoadmap)
