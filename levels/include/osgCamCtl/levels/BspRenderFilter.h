#pragma once
// Hides what Quake 3 does not draw in the node OSG's bsp plugin (Q3BSPReader) returns: the
// plugin makes one drawable per face whatever its shader, so clip, trigger, hint and nodraw
// surfaces, and faces whose texture it found no image for (it draws those white, polygons as
// wireframes), show up as white boxes. Their drawables get node mask 0: culling and
// SceneCollision (whose traversal mask meets no bit of 0) skip them.
// A face without an image of its shader's name whose shader script draws one (a beam, a
// flame, a terrain blend, a window: ShaderScript::image, found in the level's folder
// …/maps/x.bsp → …/) is drawn with that image instead, blended as the script says
// (additive, alpha-blended or alpha-tested; unlit, as the plugin binds it no lightmap):
// hiding those would leave holes (islanddm's terrain is 600 such faces).
//
// The plugin's drawables are matched to the .bsp's faces by the order it builds them in
// (OSG 3.6 Q3BSPReader::convertFromBSP, one Geode): every mesh face (type 3) in file order,
// then every polygon face (type 1), then each patch (type 2) as one drawable per 3 × 3 piece;
// billboards make none. BspRepair keeps that order, so the filter works before or after it.
// It also mends the plugin's triangles of polygon faces: it draws each as a triangle fan
// over the face's vertices, right for convex polygons only; q3map2's merged (meta) surfaces
// are not, and their fans cover holes and miss floors (on oa_dm1 about a fifth of the rays
// cast from the spawn points meet such a wrong triangle or pass a missing one). The face's
// mesh vertices, its true triangles, replace the fan.
// Sky faces: the plugin has no image for a sky shader; its skyParms name a far box in env/
// (six images), which the faces then show, looked up by view direction as Quake 3 does. A
// sky shader without a box (cloud layers only) is hidden: the clear colour stands in for it.
//
//   osg::ref_ptr<osg::Node> level = SceneLoader::loadOne(bsp);   // or OpenArenaLevel::load
//   BspRenderFilter::apply(*level, BspLevelGeometry::read(bsp));
#include <osg/Node>

#include "osgCamCtl/levels/BspLevelGeometry.h"

namespace osgCamCtl {

class BspRenderFilter {
 public:
  struct Report {
    unsigned drawables = 0;     // the plugin's, matched to faces
    unsigned undrawn = 0;       // hidden: nodraw, hint, skip, clip or trigger shaders
    unsigned untextured = 0;    // hidden: no image for the face's texture (sky included)
    unsigned retextured = 0;    // drawn with their shader script's image instead
    unsigned sky = 0;           // sky faces drawn with their shader's sky box
    unsigned triangulated = 0;  // polygon faces whose fan became their mesh triangles
    unsigned hidden() const { return undrawn + untextured; }
  };
  // Throws camctl::Error if `level` holds no Geode with the drawables the plugin makes for
  // `geometry`'s level (another file, or a node not from the plugin). Idempotent.
  static Report apply(osg::Node& level, const BspLevelGeometry& geometry);
};

}  // namespace osgCamCtl
