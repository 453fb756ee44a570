#pragma once
// Quake 3's sky box as OSG state for the sky faces of a level the bsp plugin read: a
// shader's skyParms name a far box, six images BOX_rt, _bk, _lf, _ft, _up, _dn (.tga or
// .jpg); a fragment program looks each pixel's direction from the eye up in them, with the
// orientation of ioquake3's tr_sky.c (st_to_vec: rt is +x, lf +y, up +z in Quake's axes).
// The faces keep their depth: they are the level's boundary, the box is seen through them.
#include <osg/StateSet>
#include <osg/ref_ptr>

#include <filesystem>
#include <string>

namespace osgCamCtl::detail {

class SkyBoxState {
 public:
  // The state for box `box` (e.g. "env/sky1/sky001") under `root`; null if an image is missing.
  static osg::ref_ptr<osg::StateSet> create(const std::filesystem::path& root,
                                            const std::string& box);
};

}  // namespace osgCamCtl::detail
