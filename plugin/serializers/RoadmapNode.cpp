// Object wrapper of osgCamCtl::RoadmapNode: the roadmap file reference and the
// visualization settings (mask, focus, sphere opacity and style, highlighted path and its
// width and color). The node's children are written by the osg::Group wrapper.
//
// The roadmap itself is not written: save it separately (RoadmapNode::saveRoadmap or
// osgDB::writeNodeFile(node, "level.camroadmap")) and keep the reference; on reading, a
// relative file name is resolved like any other data file of the scene (the folder of the
// .osgt/.osgb first, through the options' database path, then osgDB's data path). A node
// with setEmbedRoadmap(true) instead carries the roadmap file's bytes in the scene (hex
// text in .osgt, raw bytes in .osgb); an embedded roadmap takes precedence over the file.
// A missing or bad roadmap file is reported with OSG_WARN (camctl's message) and leaves
// the node without a roadmap; the rest of the scene still loads.
#include <osgCamCtl/RoadmapNode.h>
#include <osgDB/FileUtils>
#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "camctl/Error.h"
#include "camctl/planning/RoadmapFile.h"

using osgCamCtl::RoadmapNode;

namespace {

// No roadmap comes close (a few MB for thousands of spheres); larger sizes are corruption.
constexpr unsigned int kMaxEmbeddedBytes = 1u << 30;
constexpr std::size_t kHexBytesPerLine = 32;

template <typename Apply>
bool applyOrWarn(Apply apply) {
  try {
    apply();
  } catch (const std::exception& error) {
    OSG_WARN << "osgCamCtl::RoadmapNode: " << error.what() << std::endl;
    return false;
  }
  return true;
}

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

const char* styleName(RoadmapNode::SphereStyle style) {
  return style == RoadmapNode::Wireframe ? "Wireframe" : "Translucent";
}

struct VisualizationBit {
  unsigned int bit;
  const char* name;
};
constexpr VisualizationBit kBits[] = {{RoadmapNode::Spheres, "Spheres"},
                                      {RoadmapNode::Portals, "Portals"},
                                      {RoadmapNode::Edges, "Edges"}};

}  // namespace

// --- EmbeddedRoadmap: the roadmap file's bytes (only with setEmbedRoadmap(true)) ----------
static bool checkEmbeddedRoadmap(const RoadmapNode& node) {
  return node.getEmbedRoadmap() && node.getRoadmap();
}
static bool writeEmbeddedRoadmap(osgDB::OutputStream& os, const RoadmapNode& node) {
  const std::vector<std::uint8_t> bytes = camctl::RoadmapFile::encode(*node.getRoadmap());
  os.writeSize(static_cast<unsigned int>(bytes.size()));
  if (os.isBinary()) {
    os.writeCharArray(reinterpret_cast<const char*>(bytes.data()),
                      static_cast<unsigned int>(bytes.size()));
    return true;
  }
  static constexpr char kDigits[] = "0123456789abcdef";
  os << os.BEGIN_BRACKET << std::endl;
  for (std::size_t at = 0; at < bytes.size(); at += kHexBytesPerLine) {
    std::string line;
    for (std::size_t i = at; i < std::min(bytes.size(), at + kHexBytesPerLine); ++i) {
      line += kDigits[bytes[i] >> 4];
      line += kDigits[bytes[i] & 15];
    }
    os << line << std::endl;
  }
  os << os.END_BRACKET << std::endl;
  return true;
}
static bool readEmbeddedRoadmap(osgDB::InputStream& is, RoadmapNode& node) {
  const unsigned int size = is.readSize();
  if (size > kMaxEmbeddedBytes) {
    is.throwException("RoadmapNode: embedded roadmap size out of range");
    return false;
  }
  std::vector<std::uint8_t> bytes(size);
  if (is.isBinary()) {
    if (size > 0) is.readCharArray(reinterpret_cast<char*>(bytes.data()), size);
  } else {
    is >> is.BEGIN_BRACKET;
    std::size_t at = 0;
    while (at < size && !is.getException()) {
      std::string line;
      is >> line;
      if (line.empty() || line.size() % 2 || at + line.size() / 2 > size) {
        is.throwException("RoadmapNode: malformed embedded roadmap");
        return false;
      }
      for (std::size_t i = 0; i < line.size(); i += 2) {
        const int high = hexValue(line[i]), low = hexValue(line[i + 1]);
        if (high < 0 || low < 0) {
          is.throwException("RoadmapNode: malformed embedded roadmap");
          return false;
        }
        bytes[at++] = static_cast<std::uint8_t>(high * 16 + low);
      }
    }
    is >> is.END_BRACKET;
  }
  if (is.getException()) return false;
  return applyOrWarn([&] {
    node.setRoadmap(std::make_shared<const camctl::Roadmap>(
        camctl::RoadmapFile::decode(bytes, "embedded roadmap of an osgCamCtl::RoadmapNode")));
    node.setEmbedRoadmap(true);
  });
}

// --- FileName: the .camroadmap reference, loaded on reading -----------------------------
static bool checkFileName(const RoadmapNode& node) {
  return !node.getFileName().empty();
}
static bool writeFileName(osgDB::OutputStream& os, const RoadmapNode& node) {
  os.writeWrappedString(node.getFileName());
  os << std::endl;
  return true;
}
static bool readFileName(osgDB::InputStream& is, RoadmapNode& node) {
  std::string name;
  is.readWrappedString(name);
  if (is.getException()) return false;
  if (node.getRoadmap()) {  // embedded: the reference is kept, the file is not needed
    node.setFileName(name);
    return true;
  }
  const std::string found = osgDB::findDataFile(name, is.getOptions());
  const bool ok = applyOrWarn([&] {
    if (found.empty())
      throw camctl::Error(std::string("roadmap file '").append(name).append("' not found"));
    node.loadRoadmap(found);
  });
  node.setFileName(name);  // as written (relative names stay relative to the scene)
  return ok;
}

// --- visualization settings ----------------------------------------------------------------
static bool checkVisualization(const RoadmapNode& node) {
  return node.getVisualization() != RoadmapNode::None;
}
static bool writeVisualization(osgDB::OutputStream& os, const RoadmapNode& node) {
  std::string names;
  for (const VisualizationBit& bit : kBits)
    if (node.getVisualization() & bit.bit) names.append(names.empty() ? "" : "|").append(bit.name);
  os << (names.empty() ? std::string("None") : names) << std::endl;
  return true;
}
static bool readVisualization(osgDB::InputStream& is, RoadmapNode& node) {
  std::string names;
  is >> names;
  unsigned int mask = RoadmapNode::None;
  std::size_t at = 0;
  while (at <= names.size()) {
    const std::size_t bar = std::min(names.find('|', at), names.size());
    const std::string name = names.substr(at, bar - at);
    bool known = name == "None";
    for (const VisualizationBit& bit : kBits)
      if (name == bit.name) {
        mask |= bit.bit;
        known = true;
      }
    if (!known) {
      OSG_WARN << "osgCamCtl::RoadmapNode: unknown visualization '" << name << "'" << std::endl;
      return false;
    }
    at = bar + 1;
  }
  node.setVisualization(mask);
  return true;
}

static bool checkFocus(const RoadmapNode& node) {
  return node.getFocus().has_value();
}
static bool writeFocus(osgDB::OutputStream& os, const RoadmapNode& node) {
  os << *node.getFocus() << std::endl;
  return true;
}
static bool readFocus(osgDB::InputStream& is, RoadmapNode& node) {
  osg::Vec3f focus;
  is >> focus;
  node.setFocus(focus);
  return true;
}

static bool checkSphereOpacity(const RoadmapNode& node) {
  return node.getSphereOpacity() != RoadmapNode::kDefaultSphereOpacity;
}
static bool writeSphereOpacity(osgDB::OutputStream& os, const RoadmapNode& node) {
  os << node.getSphereOpacity() << std::endl;
  return true;
}
static bool readSphereOpacity(osgDB::InputStream& is, RoadmapNode& node) {
  float opacity = RoadmapNode::kDefaultSphereOpacity;
  is >> opacity;
  node.setSphereOpacity(opacity);
  return true;
}

static bool checkSphereStyle(const RoadmapNode& node) {
  return node.getSphereStyle() != RoadmapNode::Translucent;
}
static bool writeSphereStyle(osgDB::OutputStream& os, const RoadmapNode& node) {
  os << std::string(styleName(node.getSphereStyle())) << std::endl;
  return true;
}
static bool readSphereStyle(osgDB::InputStream& is, RoadmapNode& node) {
  std::string name;
  is >> name;
  for (const RoadmapNode::SphereStyle style : {RoadmapNode::Translucent, RoadmapNode::Wireframe})
    if (name == styleName(style)) {
      node.setSphereStyle(style);
      return true;
    }
  OSG_WARN << "osgCamCtl::RoadmapNode: unknown sphere style '" << name << "'" << std::endl;
  return false;
}

static bool checkHighlightedPath(const RoadmapNode& node) {
  return !node.getHighlightedPath().empty();
}
static bool writeHighlightedPath(osgDB::OutputStream& os, const RoadmapNode& node) {
  os.writeSize(static_cast<unsigned int>(node.getHighlightedPath().size()));
  os << os.BEGIN_BRACKET << std::endl;
  for (const osg::Vec3& p : node.getHighlightedPath()) os << p << std::endl;
  os << os.END_BRACKET << std::endl;
  return true;
}
static bool readHighlightedPath(osgDB::InputStream& is, RoadmapNode& node) {
  const unsigned int count = is.readSize();
  if (count > kMaxEmbeddedBytes / sizeof(osg::Vec3)) {
    is.throwException("RoadmapNode: highlighted path size out of range");
    return false;
  }
  std::vector<osg::Vec3> path;
  is >> is.BEGIN_BRACKET;
  for (unsigned int i = 0; i < count && !is.getException(); ++i) {
    osg::Vec3f p;
    is >> p;
    path.push_back(p);
  }
  is >> is.END_BRACKET;
  if (is.getException()) return false;
  node.setHighlightedPath(std::move(path));
  return true;
}

static bool checkPathWidth(const RoadmapNode& node) {
  return node.getPathWidth() != RoadmapNode::kDefaultPathWidth;
}
static bool writePathWidth(osgDB::OutputStream& os, const RoadmapNode& node) {
  os << node.getPathWidth() << std::endl;
  return true;
}
static bool readPathWidth(osgDB::InputStream& is, RoadmapNode& node) {
  float width = RoadmapNode::kDefaultPathWidth;
  is >> width;
  return applyOrWarn([&] { node.setPathWidth(width); });
}

static bool checkPathColor(const RoadmapNode& node) {
  return node.getPathColor() != RoadmapNode::defaultPathColor();
}
static bool writePathColor(osgDB::OutputStream& os, const RoadmapNode& node) {
  os << node.getPathColor() << std::endl;
  return true;
}
static bool readPathColor(osgDB::InputStream& is, RoadmapNode& node) {
  osg::Vec4f color;
  is >> color;
  node.setPathColor(color);
  return true;
}

// The embedded roadmap comes before the file name, so that a scene carrying both does not
// need (or warn about) the file.
REGISTER_OBJECT_WRAPPER(osgCamCtl_RoadmapNode, new osgCamCtl::RoadmapNode, osgCamCtl::RoadmapNode,
                        "osg::Object osg::Node osg::Group osgCamCtl::RoadmapNode") {
  ADD_USER_SERIALIZER(EmbeddedRoadmap);
  ADD_USER_SERIALIZER(FileName);
  ADD_USER_SERIALIZER(Visualization);
  ADD_USER_SERIALIZER(Focus);
  ADD_USER_SERIALIZER(SphereOpacity);
  ADD_USER_SERIALIZER(SphereStyle);
  ADD_USER_SERIALIZER(HighlightedPath);
  ADD_USER_SERIALIZER(PathWidth);
  ADD_USER_SERIALIZER(PathColor);
}
