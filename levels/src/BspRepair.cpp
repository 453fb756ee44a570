#include "osgCamCtl/levels/BspRepair.h"

#include <osg/Geometry>
#include <osg/NodeVisitor>
#include <osg/TexEnvCombine>
#include <osg/Texture>
#include <osgDB/FileNameUtils>

namespace osgCamCtl {

namespace {

// OSG 3.6's Q3BSPReader tessellates each piece of a curved surface (a biquadratic patch)
// into a (t+1) x (t+1) vertex grid, t = 8, but then adds the triangle strip of *all* rows
// t times where it meant one strip per row: each curved triangle comes out t times, and
// the rows are joined by triangles that cut across the surface (oa_ctf2: 576k triangles
// instead of 68k). This turns exactly that pattern back into the t row strips.
class PatchStripRepair : public osg::NodeVisitor {
 public:
  PatchStripRepair() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
  unsigned repaired = 0;

  void apply(osg::Geometry& geometry) override {
    const unsigned t = geometry.getNumPrimitiveSets();
    const osg::Array* vertices = geometry.getVertexArray();
    if (t < 2 || !vertices || vertices->getNumElements() != (t + 1) * (t + 1)) return;
    const unsigned row = 2 * (t + 1);  // indices per row strip
    auto strip = [&](unsigned i) {
      auto* set = dynamic_cast<osg::DrawElementsUInt*>(geometry.getPrimitiveSet(i));
      return set && set->getMode() == osg::PrimitiveSet::TRIANGLE_STRIP && set->size() == t * row
                 ? set
                 : nullptr;
    };
    osg::ref_ptr<osg::DrawElementsUInt> all = strip(0);
    if (!all) return;
    for (unsigned i = 1; i < t; ++i)
      if (const osg::DrawElementsUInt* other = strip(i); !other || *other != *all) return;
    for (unsigned r = 0; r < t; ++r)  // row r alternates grid rows r + 1 and r
      for (unsigned p = 0; p <= t; ++p)
        if ((*all)[(r * (t + 1) + p) * 2] != (r + 1) * (t + 1) + p ||
            (*all)[(r * (t + 1) + p) * 2 + 1] != r * (t + 1) + p)
          return;
    geometry.removePrimitiveSet(0, t);
    for (unsigned r = 0; r < t; ++r)
      geometry.addPrimitiveSet(new osg::DrawElementsUInt(
          osg::PrimitiveSet::TRIANGLE_STRIP, all->begin() + r * row, all->begin() + (r + 1) * row));
    ++repaired;
  }
};

// Unit 0 the surface texture, unit 1 its lightmap (or, for mesh faces, the same texture
// again): the lightmap stage gets the overbright factor, the doubled binding goes. Faces
// without a lightmap get the plugin's 1×1 white one; Quake 3 draws them unlit (sky, liquids,
// fullbright shaders), so they keep the plain texture.
class LightingRepair : public osg::NodeVisitor {
 public:
  LightingRepair() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN), _overbright(new osg::TexEnvCombine) {
    _overbright->setCombine_RGB(osg::TexEnvCombine::MODULATE);
    _overbright->setSource0_RGB(osg::TexEnvCombine::PREVIOUS);
    _overbright->setSource1_RGB(osg::TexEnvCombine::TEXTURE);
    _overbright->setScale_RGB(BspRepair::kOverbright);
    _overbright->setCombine_Alpha(osg::TexEnvCombine::REPLACE);
    _overbright->setSource0_Alpha(osg::TexEnvCombine::PREVIOUS);
  }
  unsigned lightmapped = 0, models = 0;

  void apply(osg::Geometry& geometry) override {
    osg::StateSet* state = geometry.getStateSet();
    if (!state) return;
    const osg::StateAttribute* surface =
        state->getTextureAttribute(0, osg::StateAttribute::TEXTURE);
    const osg::StateAttribute* second = state->getTextureAttribute(1, osg::StateAttribute::TEXTURE);
    if (!second) return;
    const auto* lightmap = dynamic_cast<const osg::Texture*>(second);
    const osg::Image* image = lightmap ? lightmap->getImage(0) : nullptr;
    if (image && image->s() == 1 && image->t() == 1) return;  // the plugin's white: unlit
    if (second == surface) {
      state->removeTextureAttribute(1, osg::StateAttribute::TEXTURE);
      ++models;
    } else if (!state->getTextureAttribute(1, osg::StateAttribute::TEXENV)) {
      state->setTextureAttribute(1, _overbright.get());
      ++lightmapped;
    }
  }

 private:
  osg::ref_ptr<osg::TexEnvCombine> _overbright;
};

}  // namespace

BspRepair::Report BspRepair::apply(osg::Node& level) {
  PatchStripRepair patches;
  level.accept(patches);
  LightingRepair lighting;
  level.accept(lighting);
  return {patches.repaired, lighting.lightmapped, lighting.models};
}

BspRepair::Report BspRepair::applyIfBsp(const std::string& file, osg::Node& node) {
  return osgDB::getLowerCaseFileExtension(file) == "bsp" ? apply(node) : Report{};
}

}  // namespace osgCamCtl
