#include "osgCamCtl/levels/BspRenderFilter.h"

#include <osg/Geode>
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
