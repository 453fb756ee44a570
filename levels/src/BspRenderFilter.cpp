#include "osgCamCtl/levels/BspRenderFilter.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/NodeVisitor>
#include <osg/Texture>

#include <string>
#include <vector>

#include "camctl/Error.h"
#include "osgCamCtl/levels/Q3Flags.h"

namespace osgCamCtl {

namespace {

struct GeodeFinder : osg::NodeVisitor {
  GeodeFinder() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
  std::vector<osg::Geode*> geodes;
  void apply(osg::Geode& geode) override { geodes.push_back(&geode); }
};

// The face behind each of the plugin's drawables, in the order it adds them.
std::vector<int> drawableFaces(const BspLumps& lumps) {
  std::vector<int> faces;
  for (int type : {BspLumps::Mesh, BspLumps::Polygon})
    for (std::size_t f = 0; f < lumps.faces.size(); ++f)
      if (lumps.faces[f].type == type) faces.push_back(static_cast<int>(f));
  for (std::size_t f = 0; f < lumps.faces.size(); ++f) {
    const BspLumps::Face& face = lumps.faces[f];
    if (face.type != BspLumps::Patch) continue;
    const int pieces = ((face.patchWidth - 1) / 2) * ((face.patchHeight - 1) / 2);
    faces.insert(faces.end(), static_cast<std::size_t>(pieces), static_cast<int>(f));
  }
  return faces;
}

bool textured(const osg::Drawable& drawable) {
  const osg::StateSet* state = drawable.getStateSet();
  const auto* texture = state ? dynamic_cast<const osg::Texture*>(
                                    state->getTextureAttribute(0, osg::StateAttribute::TEXTURE))
                              : nullptr;
  return texture && texture->getImage(0);
}

// The plugin draws a polygon face as a triangle fan over its vertices; q3map2's merged (meta)
// surfaces are not fans of their vertices, so the fan covers holes and misses parts. The
// face's mesh vertices are its true triangles: they replace the fan. False if already done.
bool triangulate(osg::Drawable& drawable, const BspLumps& lumps, const BspLumps::Face& face) {
  auto* geometry = drawable.asGeometry();
  if (!geometry || geometry->getNumPrimitiveSets() != 1 || face.meshVertCount < 3) return false;
  const auto* fan = dynamic_cast<const osg::DrawArrays*>(geometry->getPrimitiveSet(0));
  if (!fan || fan->getMode() != osg::PrimitiveSet::TRIANGLE_FAN ||
      fan->getFirst() != face.firstVertex || fan->getCount() != face.vertexCount)
    return false;
  osg::ref_ptr<osg::DrawElementsUInt> triangles =
      new osg::DrawElementsUInt(osg::PrimitiveSet::TRIANGLES);
  for (int k = 0; k + 2 < face.meshVertCount; k += 3)
    for (int corner = 0; corner < 3; ++corner)
      triangles->push_back(static_cast<unsigned>(
          face.firstVertex +
          lumps.meshVerts[static_cast<std::size_t>(face.firstMeshVert + k + corner)]));
  geometry->setPrimitiveSet(0, triangles.get());
  return true;
}

}  // namespace

BspRenderFilter::Report BspRenderFilter::apply(osg::Node& level, const BspLevelGeometry& geometry) {
  const std::vector<int> faces = drawableFaces(geometry.lumps());
  GeodeFinder finder;
  level.accept(finder);
  osg::Geode* plugin = nullptr;
  for (osg::Geode* geode : finder.geodes)
    if (geode->getNumDrawables() == faces.size()) plugin = geode;
  if (!plugin)
    throw camctl::Error(
        "cannot filter the level's drawables: no node of " + std::to_string(faces.size()) +
        " drawables, as OSG's bsp plugin makes for this level, in '" + level.getName() + "'");
  Report report;
  report.drawables = static_cast<unsigned>(faces.size());
  for (unsigned i = 0; i < plugin->getNumDrawables(); ++i) {
    osg::Drawable* drawable = plugin->getDrawable(i);
    const BspLumps::Face& face = geometry.lumps().faces[static_cast<std::size_t>(faces[i])];
    if (face.type == BspLumps::Polygon && triangulate(*drawable, geometry.lumps(), face))
      ++report.triangulated;
    const BspLevelGeometry::Shader& shader = geometry.shader(face.shader);
    const bool clipOrTrigger = !(shader.contents & Q3Contents::Solid) &&
                               (shader.contents & (Q3Contents::PlayerClip | Q3Contents::Trigger));
    if (!shader.drawn() || clipOrTrigger) {
      ++report.undrawn;
    } else if (!textured(*drawable)) {
      ++report.untextured;
      if (shader.surface & Q3Surface::Sky) ++report.sky;
    } else {
      continue;
    }
    drawable->setNodeMask(0);
  }
  return report;
}

}  // namespace osgCamCtl
