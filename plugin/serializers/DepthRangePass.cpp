// Object wrapper of osgCamCtl::DepthRangePass: resolution, traversal mask (labels),
// clip range, read-back and whether the children are drawn. A reused input depth
// texture is a run-time connection and is not written.
#include <osgCamCtl/DepthRangePass.h>
#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>

#include "camctl/Error.h"

using osgCamCtl::DepthRangePass;

static bool checkClipRange(const DepthRangePass& pass) {
  return pass.getClipRange().near != 0.0 || pass.getClipRange().far != 0.0;
}
static bool writeClipRange(osgDB::OutputStream& os, const DepthRangePass& pass) {
  os << pass.getClipRange().near << pass.getClipRange().far << std::endl;
  return true;
}
static bool readClipRange(osgDB::InputStream& is, DepthRangePass& pass) {
  camctl::DepthRange range;
  is >> range.near >> range.far;
  try {
    pass.setClipRange(range);
  } catch (const camctl::Error& error) {
    OSG_WARN << "osgCamCtl::DepthRangePass: " << error.what() << std::endl;
    return false;
  }
  return true;
}

static bool checkResolution(const DepthRangePass&) {
  return true;
}
static bool writeResolution(osgDB::OutputStream& os, const DepthRangePass& pass) {
  os << pass.getResolution().x() << pass.getResolution().y() << std::endl;
  return true;
}
static bool readResolution(osgDB::InputStream& is, DepthRangePass& pass) {
  int width = 0, height = 0;
  is >> width >> height;
  try {
    pass.setResolution(osg::Vec2i(width, height));
  } catch (const camctl::Error& error) {
    OSG_WARN << "osgCamCtl::DepthRangePass: " << error.what() << std::endl;
    return false;
  }
  return true;
}

REGISTER_OBJECT_WRAPPER(osgCamCtl_DepthRangePass, new osgCamCtl::DepthRangePass,
                        osgCamCtl::DepthRangePass,
                        "osg::Object osg::Node osg::Group osgCamCtl::DepthRangePass") {
  ADD_USER_SERIALIZER(Resolution);
  ADD_HEXINT_SERIALIZER(TraversalMask, 0xffffffff);
  ADD_USER_SERIALIZER(ClipRange);
  ADD_BOOL_SERIALIZER(ReadBack, false);
  ADD_BOOL_SERIALIZER(DrawChildren, true);
}
