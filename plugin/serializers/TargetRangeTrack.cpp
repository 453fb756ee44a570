// Object wrapper of osgCamCtl::TargetRangeTrack: the key-framed target range.
#include <osgCamCtl/TargetRangeTrack.h>
#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>

#include "camctl/Error.h"

using osgCamCtl::TargetRangeTrack;

static bool checkKeys(const TargetRangeTrack& track) {
  return !track.empty();
}
static bool writeKeys(osgDB::OutputStream& os, const TargetRangeTrack& track) {
  os.writeSize(track.getKeys().size());
  os << os.BEGIN_BRACKET << std::endl;
  for (const auto& [time, range] : track.getKeys())
    os << time << range.near << range.far << std::endl;
  os << os.END_BRACKET << std::endl;
  return true;
}
static bool readKeys(osgDB::InputStream& is, TargetRangeTrack& track) {
  const unsigned int count = is.readSize();
  is >> is.BEGIN_BRACKET;
  bool ok = true;
  for (unsigned int i = 0; i < count; ++i) {
    double time = 0.0;
    camctl::DepthRange range;
    is >> time >> range.near >> range.far;
    try {
      track.addKey(time, range);
    } catch (const camctl::Error& error) {
      OSG_WARN << "osgCamCtl::TargetRangeTrack: " << error.what() << std::endl;
      ok = false;
    }
  }
  is >> is.END_BRACKET;
  return ok;
}

REGISTER_OBJECT_WRAPPER(osgCamCtl_TargetRangeTrack, new osgCamCtl::TargetRangeTrack,
                        osgCamCtl::TargetRangeTrack, "osg::Object osgCamCtl::TargetRangeTrack") {
  ADD_USER_SERIALIZER(Keys);
}
