#include "osgCamCtl/RoadmapNode.h"

#include <osg/BlendFunc>
#include <osg/CullFace>
#include <osg/Depth>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/NodeVisitor>
#include <osg/StateSet>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <utility>

#include "camctl/Error.h"
#include "camctl/planning/RoadmapFile.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/SceneCollision.h"

namespace osgCamCtl {
namespace {

// The unit icosphere: an icosahedron whose 20 faces are each split into 4 (midpoints
// pushed onto the sphere): 42 vertices, 80 triangles.
struct UnitSphere {
  std::vector<osg::Vec3> vertices;
  std::vector<std::array<unsigned int, 3>> triangles;
};

const UnitSphere& unitSphere() {
  static const UnitSphere sphere = [] {
    UnitSphere s;
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    const float base[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                               {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                               {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (const auto& v : base) {
      osg::Vec3 p(v[0], v[1], v[2]);
      p.normalize();
      s.vertices.push_back(p);
    }
    const unsigned int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    std::map<std::pair<unsigned int, unsigned int>, unsigned int> midpoints;
    auto midpoint = [&](unsigned int a, unsigned int b) {
      const auto key = std::minmax(a, b);
      if (const auto found = midpoints.find(key); found != midpoints.end()) return found->second;
      osg::Vec3 p = (s.vertices[a] + s.vertices[b]) * 0.5f;
      p.normalize();
      s.vertices.push_back(p);
      const auto index = static_cast<unsigned int>(s.vertices.size() - 1);
      midpoints.emplace(key, index);
      return index;
    };
    for (const auto& f : faces) {
      const unsigned int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]),
                         ca = midpoint(f[2], f[0]);
      s.triangles.push_back({f[0], ab, ca});
      s.triangles.push_back({f[1], bc, ab});
      s.triangles.push_back({f[2], ca, bc});
      s.triangles.push_back({ab, bc, ca});
    }
    return s;
  }();
  return sphere;
}

osg::Vec4ub toBytes(const osg::Vec4& c) {
  auto byte = [](float v) {
    return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return {byte(c.r()), byte(c.g()), byte(c.b()), byte(c.a())};
}

// An orthonormal pair spanning the plane orthogonal to the unit vector n.
void planeBasis(const osg::Vec3& n, osg::Vec3& u, osg::Vec3& v) {
  const osg::Vec3 helper = std::abs(n.x()) < 0.9f ? osg::Vec3(1, 0, 0) : osg::Vec3(0, 1, 0);
  u = n ^ helper;
  u.normalize();
  v = n ^ u;
}

// A circle of kCircleSegments vertices as GL_LINES index pairs.
void addCircle(osg::Vec3Array& vertices, osg::Vec4ubArray& colors, osg::DrawElementsUInt& lines,
               const osg::Vec3& center, const osg::Vec3& u, const osg::Vec3& v, float radius,
               const osg::Vec4ub& color) {
  constexpr int n = RoadmapNode::kCircleSegments;
  const auto first = static_cast<unsigned int>(vertices.size());
  for (int k = 0; k < n; ++k) {
    const float angle = 2.0f * osg::PIf * static_cast<float>(k) / n;
    vertices.push_back(center + (u * std::cos(angle) + v * std::sin(angle)) * radius);
    colors.push_back(color);
    lines.push_back(first + k);
    lines.push_back(first + (k + 1) % n);
  }
}

osg::ref_ptr<osg::Geometry> newGeometry(osg::Vec3Array* vertices, osg::Vec4ubArray* colors) {
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setUseDisplayList(false);
  geometry->setUseVertexBufferObjects(true);
  geometry->setVertexArray(vertices);
  geometry->setColorArray(colors, osg::Array::BIND_PER_VERTEX);
  return geometry;
}

void unlitLines(osg::StateSet& state, float width) {
  state.setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  state.setAttributeAndModes(new osg::LineWidth(width));
}

}  // namespace

RoadmapNode::RoadmapNode() {
  // The drawables are (re)built in the update traversal when dirty.
  setNumChildrenRequiringUpdateTraversal(getNumChildrenRequiringUpdateTraversal() + 1);
}

RoadmapNode::RoadmapNode(std::shared_ptr<const camctl::Roadmap> roadmap) : RoadmapNode() {
  _roadmap = std::move(roadmap);
}

RoadmapNode::RoadmapNode(const RoadmapNode& other, const osg::CopyOp& copyop)
    : osg::Group(other, copyop),
      _roadmap(other._roadmap),
      _collision(other._collision),
      _occluders(other._occluders),
      _fileName(other._fileName),
      _embedRoadmap(other._embedRoadmap),
      _visualization(other._visualization),
      _focus(other._focus),
      _sphereOpacity(other._sphereOpacity),
      _sphereStyle(other._sphereStyle),
      _path(other._path),
      _pathWidth(other._pathWidth),
      _pathColor(other._pathColor) {
  setNumChildrenRequiringUpdateTraversal(getNumChildrenRequiringUpdateTraversal() + 1);
}

RoadmapNode::~RoadmapNode() = default;

osg::ref_ptr<RoadmapNode> RoadmapNode::build(osg::Node& scene,
                                             const camctl::RoadmapSettings& settings,
                                             camctl::RoadmapBuilder::Progress progress) {
  return build(std::make_shared<const camctl::CollisionScene>(SceneCollision::triangles(scene)),
               settings, std::move(progress));
}

osg::ref_ptr<RoadmapNode> RoadmapNode::build(camctl::TriangleSoup collision,
                                             camctl::TriangleSoup occluders,
                                             const camctl::RoadmapSettings& settings,
                                             camctl::RoadmapBuilder::Progress progress) {
  return build(std::make_shared<const camctl::CollisionScene>(std::move(collision)), settings,
               std::move(progress),
               std::make_shared<const camctl::CollisionScene>(std::move(occluders)));
}

osg::ref_ptr<RoadmapNode> RoadmapNode::build(
    std::shared_ptr<const camctl::CollisionScene> collision,
    const camctl::RoadmapSettings& settings, camctl::RoadmapBuilder::Progress progress,
    std::shared_ptr<const camctl::CollisionScene> occluders) {
  if (!collision) throw camctl::Error("roadmap: no collision scene");
  camctl::RoadmapBuilder builder(*collision, settings, occluders.get());
  builder.setProgress(std::move(progress));
  osg::ref_ptr<RoadmapNode> node =
      new RoadmapNode(std::make_shared<const camctl::Roadmap>(builder.build()));
  node->setCollision(std::move(collision));
  node->setOccluders(std::move(occluders));
  return node;
}

osg::ref_ptr<RoadmapNode> RoadmapNode::buildForSpheres(osg::Node& scene,
                                                       const camctl::RoadmapSettings& settings,
                                                       std::size_t spheres,
                                                       camctl::RoadmapBuilder::Progress progress) {
  auto collision = std::make_shared<const camctl::CollisionScene>(SceneCollision::triangles(scene));
  camctl::RoadmapSettings chosen = settings;
  chosen.cellSize = camctl::RoadmapBudget::cellSize(*collision, settings, spheres);
  return build(std::move(collision), chosen, std::move(progress));
}

bool RoadmapNode::attachCollision(const osg::Node& scene) {
  if (!_roadmap) return false;
  const camctl::RoadmapBuildInfo& info = _roadmap->info();
  // Breadth first, so the largest matching part is found first; roadmap nodes are not
  // part of the level.
  std::deque<std::pair<const osg::Node*, int>> open{{&scene, 0}};
  for (int tried = 0; !open.empty() && tried < kMaxCollisionCandidates; ++tried) {
    const auto [node, depth] = open.front();
    open.pop_front();
    if (dynamic_cast<const RoadmapNode*>(node)) continue;
    camctl::TriangleSoup soup = SceneCollision::triangles(*node);
    if (soup.triangleCount() > 0 && soup.fingerprint() == info.sceneFingerprint) {
      setCollision(std::make_shared<const camctl::CollisionScene>(std::move(soup)));
      return true;
    }
    if (const osg::Group* group = node->asGroup(); group && depth < kMaxCollisionDepth)
      for (unsigned i = 0; i < group->getNumChildren(); ++i)
        open.emplace_back(group->getChild(i), depth + 1);
  }
  return false;
}

void RoadmapNode::setRoadmap(std::shared_ptr<const camctl::Roadmap> roadmap) {
  {
    const std::lock_guard<std::mutex> lock(_mutex);
    _roadmap = std::move(roadmap);
  }
  markDirty();
}

void RoadmapNode::loadRoadmap(const std::filesystem::path& path) {
  auto roadmap = std::make_shared<const camctl::Roadmap>(
      _collision ? camctl::RoadmapFile::read(path, _collision->triangles())
                 : camctl::RoadmapFile::read(path));
  setRoadmap(std::move(roadmap));
  _fileName = path.string();
}

void RoadmapNode::saveRoadmap(const std::filesystem::path& path) {
  if (!_roadmap)
    throw camctl::Error(std::string("cannot write roadmap file '")
                            .append(path.string())
                            .append("': the RoadmapNode holds no roadmap"));
  camctl::RoadmapFile::write(path, *_roadmap);
  _fileName = path.string();
}

void RoadmapNode::setVisualization(unsigned int mask) {
  {
    const std::lock_guard<std::mutex> lock(_mutex);
    _visualization = mask & All;
  }
  markDirty();
}

void RoadmapNode::setFocus(const osg::Vec3& focus) {
  {
    const std::lock_guard<std::mutex> lock(_mutex);
    _focus = focus;
  }
  markDirty();
}

void RoadmapNode::clearFocus() {
  {
    const std::lock_guard<std::mutex> lock(_mutex);
    _focus.reset();
  }
  markDirty();
}

void RoadmapNode::setSphereOpacity(float opacity) {
  if (std::isnan(opacity)) return;
  {
    const std::lock_guard<std::mutex> lock(_mutex);
    _sphereOpacity = std::clamp(opacity, 0.0f, 1.0f);
  }
  markDirty();
}

void RoadmapNode::setSphereStyle(SphereStyle style) {
  {
    const std::lock_guard<std::mutex> lock(_mutex);
    _sphereStyle = style;
  }
  markDirty();
}

void RoadmapNode::setHighlightedPath(std::vector<osg::Vec3> path) {
  {
    const std::lock_guard<std::mutex> lock(_mutex);
    _path = std::move(path);
  }
  markDirty();
}

void RoadmapNode::setPathWidth(float pixels) {
  if (!(pixels > 0.0f) || !std::isfinite(pixels))
    throw camctl::Error("RoadmapNode: the path width must be a finite number of pixels > 0");
  {
    const std::lock_guard<std::mutex> lock(_mutex);
    _pathWidth = pixels;
  }
  markDirty();
}

void RoadmapNode::setPathColor(const osg::Vec4& color) {
  {
    const std::lock_guard<std::mutex> lock(_mutex);
    _pathColor = color;
  }
  markDirty();
}

void RoadmapNode::markDirty() {
  _dirty = true;
  dirtyBound();
}

std::optional<std::uint32_t> RoadmapNode::getFocusSphere() const {
  if (!_focus || !_roadmap || _roadmap->sphereCount() == 0) return std::nullopt;
  const Eigen::Vector3f focus = toEigen(*_focus);
  if (const auto inside = _roadmap->sphereAt(focus)) return inside;
  // Outside the roadmap (e.g. an avatar standing on the floor, below the lowest spheres):
  // the sphere whose surface is nearest.
  std::uint32_t best = 0;
  float bestGap = std::numeric_limits<float>::infinity();
  const auto spheres = _roadmap->spheres();
  for (std::uint32_t i = 0; i < spheres.size(); ++i) {
    const float gap = (spheres[i].center - focus).norm() - spheres[i].radius;
    if (gap < bestGap) {
      bestGap = gap;
      best = i;
    }
  }
  return best;
}

std::vector<float> RoadmapNode::getFocusVisibility() const {
  const std::optional<std::uint32_t> focus = getFocusSphere();
  if (!focus) return {};
  // ch. 3 §2.1: p(S_i, S_f) from the precomputed table (1 for S_f itself).
  std::vector<float> p(_roadmap->sphereCount());
  for (std::uint32_t i = 0; i < p.size(); ++i)
    p[i] = i == *focus ? 1.0f : _roadmap->visibility().probability(i, *focus);
  return p;
}

osg::Vec4 RoadmapNode::visibilityColor(float p) {
  p = std::isnan(p) ? 0.0f : std::clamp(p, 0.0f, 1.0f);
  return {std::min(1.0f, 2.0f * (1.0f - p)), std::min(1.0f, 2.0f * p), 0.0f, 1.0f};
}

void RoadmapNode::updateVisualization() {
  if (!_dirty) return;
  const std::lock_guard<std::mutex> lock(_mutex);
  if (_dirty) rebuild();
}

void RoadmapNode::rebuild() {
  _spheres = _portals = _edges = _pathGeometry = nullptr;
  osg::ref_ptr<osg::Geode> visual = new osg::Geode;
  if (_roadmap && (_visualization & All)) {
    // One color per sphere; portals take the mean of their two spheres.
    const std::vector<float> p = getFocusVisibility();
    std::vector<osg::Vec4ub> sphereColors(_roadmap->sphereCount(), toBytes(noFocusColor()));
    for (std::size_t i = 0; i < p.size(); ++i) sphereColors[i] = toBytes(visibilityColor(p[i]));
    std::vector<osg::Vec4ub> portalColors;
    if (_visualization & (Portals | Edges)) {
      portalColors.reserve(_roadmap->nodeCount());
      for (const camctl::Portal& portal : _roadmap->portals()) {
        const osg::Vec4 color =
            p.empty() ? noFocusColor()
                      : visibilityColor(0.5f * (p[portal.spheres[0]] + p[portal.spheres[1]]));
        portalColors.push_back(toBytes(color));
      }
    }
    if ((_visualization & Spheres) && _roadmap->sphereCount() > 0)
      visual->addDrawable(_spheres = buildSpheres(sphereColors));
    if ((_visualization & Portals) && _roadmap->nodeCount() > 0)
      visual->addDrawable(_portals = buildPortals(portalColors));
    if ((_visualization & Edges) && _roadmap->edgeCount() > 0)
      visual->addDrawable(_edges = buildEdges(portalColors));
  }
  if (_path.size() >= 2) visual->addDrawable(_pathGeometry = buildPath());
  // The previous geode may still be referenced by a draw in flight: it is released with
  // its last reference, never modified.
  _visual = visual->getNumDrawables() > 0 ? visual : nullptr;
  _dirty = false;
}

osg::ref_ptr<osg::Geometry> RoadmapNode::buildSpheres(
    const std::vector<osg::Vec4ub>& colors) const {
  const auto spheres = _roadmap->spheres();
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4ubArray> vertexColors = new osg::Vec4ubArray;
  osg::ref_ptr<osg::DrawElementsUInt> elements;
  osg::ref_ptr<osg::Geometry> geometry = newGeometry(vertices.get(), vertexColors.get());
  osg::StateSet* state = geometry->getOrCreateStateSet();

  if (_sphereStyle == Wireframe) {
    // Three great circles per sphere (its xy, yz and zx planes), unlit and opaque.
    elements = new osg::DrawElementsUInt(GL_LINES);
    vertices->reserve(spheres.size() * 3 * kCircleSegments);
    vertexColors->reserve(vertices->capacity());
    elements->reserve(2 * vertices->capacity());
    const osg::Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      const osg::Vec3 c = toOsg(spheres[i].center);
      const float r = spheres[i].radius;
      addCircle(*vertices, *vertexColors, *elements, c, x, y, r, colors[i]);
      addCircle(*vertices, *vertexColors, *elements, c, y, z, r, colors[i]);
      addCircle(*vertices, *vertexColors, *elements, c, z, x, r, colors[i]);
    }
    unlitLines(*state, 1.0f);
  } else {
    // Lit, alpha-blended icospheres merged into one mesh (vertex colors drive the material).
    const UnitSphere& unit = unitSphere();
    const auto alpha = static_cast<unsigned char>(std::lround(_sphereOpacity * 255.0f));
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    elements = new osg::DrawElementsUInt(GL_TRIANGLES);
    vertices->reserve(spheres.size() * unit.vertices.size());
    normals->reserve(vertices->capacity());
    vertexColors->reserve(vertices->capacity());
    elements->reserve(spheres.size() * unit.triangles.size() * 3);
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      const osg::Vec3 c = toOsg(spheres[i].center);
      const float r = spheres[i].radius;
      const auto first = static_cast<unsigned int>(vertices->size());
      osg::Vec4ub color = colors[i];
      color.a() = alpha;
      for (const osg::Vec3& n : unit.vertices) {
        vertices->push_back(c + n * r);
        normals->push_back(n);
        vertexColors->push_back(color);
      }
      for (const auto& t : unit.triangles)
        for (const unsigned int k : t) elements->push_back(first + k);
    }
    geometry->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setColorMode(osg::Material::AMBIENT_AND_DIFFUSE);
    state->setAttributeAndModes(material.get());
    state->setMode(GL_LIGHTING, osg::StateAttribute::ON);
    state->setAttributeAndModes(new osg::CullFace(osg::CullFace::BACK));
    if (alpha < 255) {
      state->setAttributeAndModes(
          new osg::BlendFunc(osg::BlendFunc::SRC_ALPHA, osg::BlendFunc::ONE_MINUS_SRC_ALPHA));
      // Translucent shells do not hide each other (or the portals and edges inside them).
      state->setAttribute(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, /*writeMask*/ false));
      state->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
    }
  }
  geometry->addPrimitiveSet(elements.get());
  return geometry;
}

osg::ref_ptr<osg::Geometry> RoadmapNode::buildPortals(
    const std::vector<osg::Vec4ub>& colors) const {
  // Each portal as its overlap circle (centre, normal, radius; ch. 3 Fig. 2).
  const auto portals = _roadmap->portals();
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4ubArray> vertexColors = new osg::Vec4ubArray;
  osg::ref_ptr<osg::DrawElementsUInt> lines = new osg::DrawElementsUInt(GL_LINES);
  vertices->reserve(portals.size() * kCircleSegments);
  vertexColors->reserve(vertices->capacity());
  lines->reserve(2 * vertices->capacity());
  for (std::size_t i = 0; i < portals.size(); ++i) {
    const camctl::Portal& portal = portals[i];
    osg::Vec3 u, v;
    planeBasis(toOsg(portal.normal), u, v);
    addCircle(*vertices, *vertexColors, *lines, toOsg(portal.center), u, v, portal.radius,
              colors[i]);
  }
  osg::ref_ptr<osg::Geometry> geometry = newGeometry(vertices.get(), vertexColors.get());
  geometry->addPrimitiveSet(lines.get());
  unlitLines(*geometry->getOrCreateStateSet(), 1.5f);
  return geometry;
}

osg::ref_ptr<osg::Geometry> RoadmapNode::buildEdges(const std::vector<osg::Vec4ub>& colors) const {
  // The graph: a vertex at every portal centre, and within every sphere a line between
  // each pair of its portals (each edge lies in exactly one sphere: two portals share at
  // most one sphere).
  const auto portals = _roadmap->portals();
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4ubArray> vertexColors = new osg::Vec4ubArray;
  vertices->reserve(portals.size());
  vertexColors->reserve(portals.size());
  for (std::size_t i = 0; i < portals.size(); ++i) {
    vertices->push_back(toOsg(portals[i].center));
    vertexColors->push_back(colors[i]);
  }
  osg::ref_ptr<osg::DrawElementsUInt> lines = new osg::DrawElementsUInt(GL_LINES);
  lines->reserve(2 * _roadmap->edgeCount());
  for (std::uint32_t s = 0; s < _roadmap->sphereCount(); ++s) {
    const auto of = _roadmap->portalsOf(s);
    for (std::size_t a = 0; a < of.size(); ++a)
      for (std::size_t b = a + 1; b < of.size(); ++b) {
        lines->push_back(of[a]);
        lines->push_back(of[b]);
      }
  }
  osg::ref_ptr<osg::Geometry> geometry = newGeometry(vertices.get(), vertexColors.get());
  geometry->addPrimitiveSet(lines.get());
  unlitLines(*geometry->getOrCreateStateSet(), 1.0f);
  return geometry;
}

osg::ref_ptr<osg::Geometry> RoadmapNode::buildPath() const {
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array(_path.begin(), _path.end());
  osg::ref_ptr<osg::Vec4ubArray> colors = new osg::Vec4ubArray;
  colors->assign(_path.size(), toBytes(_pathColor));
  osg::ref_ptr<osg::Geometry> geometry = newGeometry(vertices.get(), colors.get());
  geometry->addPrimitiveSet(
      new osg::DrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(_path.size())));
  osg::StateSet* state = geometry->getOrCreateStateSet();
  unlitLines(*state, _pathWidth);
  // On top: no depth test, drawn after the opaque and transparent bins.
  state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
  state->setRenderBinDetails(1000, "RenderBin");
  return geometry;
}

void RoadmapNode::traverse(osg::NodeVisitor& nv) {
  const osg::NodeVisitor::VisitorType type = nv.getVisitorType();
  if (type == osg::NodeVisitor::UPDATE_VISITOR || type == osg::NodeVisitor::CULL_VISITOR)
    updateVisualization();
  // Only the cull traversal sees the drawables: they are no scene geometry (collision
  // gathering, intersections, bounds visitors pass them by).
  if (type == osg::NodeVisitor::CULL_VISITOR) {
    osg::ref_ptr<osg::Geode> visual;
    {
      const std::lock_guard<std::mutex> lock(_mutex);
      visual = _visual;
    }
    if (visual) visual->accept(nv);
  }
  osg::Group::traverse(nv);
}

void RoadmapNode::resizeGLObjectBuffers(unsigned int maxSize) {
  osg::Group::resizeGLObjectBuffers(maxSize);
  const std::lock_guard<std::mutex> lock(_mutex);
  if (_visual) _visual->resizeGLObjectBuffers(maxSize);
}

void RoadmapNode::releaseGLObjects(osg::State* state) const {
  osg::Group::releaseGLObjects(state);
  const std::lock_guard<std::mutex> lock(_mutex);
  if (_visual) _visual->releaseGLObjects(state);
}

osg::BoundingSphere RoadmapNode::computeBound() const {
  osg::BoundingSphere bound = osg::Group::computeBound();
  const std::lock_guard<std::mutex> lock(_mutex);
  osg::BoundingBox box;
  if (_roadmap && (_visualization & All) && _roadmap->sphereCount() > 0) {
    const camctl::Aabb spheres = _roadmap->bounds();
    box.expandBy(toOsg(Eigen::Vector3f(spheres.min)));
    box.expandBy(toOsg(Eigen::Vector3f(spheres.max)));
  }
  if (_path.size() >= 2)
    for (const osg::Vec3& p : _path) box.expandBy(p);
  if (box.valid()) bound.expandBy(box);
  return bound;
}

}  // namespace osgCamCtl
