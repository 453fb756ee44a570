// Object wrapper of osgCamCtl::TransitionManipulator: the motion model (max speed,
// acceleration, turn rate, up axis), the planner's parameters (camera radius, α of ch. 3
// eq. 1, refinement on/off, occlusion-map size) and the stations with their key. The
// roadmap and the occlusion-map source are run-time connections and are not written.
// A bad value read back is reported with OSG_WARN (camctl's message) and left at its
// default; the rest of the object still loads.
#include "CheckedProperty.h"  // first: the wrapper's dynamic_cast

#include <osgCamCtl/TransitionManipulator.h>

#include <vector>

using osgCamCtl::TransitionManipulator;

CAMCTL_PLANNED_CAMERA_PROPERTIES(TransitionManipulator)
CAMCTL_CHECKED_PROPERTY(TransitionManipulator, MaxAcceleration, double)
CAMCTL_CHECKED_PROPERTY(TransitionManipulator, Alpha, float)
CAMCTL_CHECKED_PROPERTY(TransitionManipulator, OcclusionMapSize, int)
CAMCTL_CHECKED_PROPERTY(TransitionManipulator, UpAxis, osg::Vec3d)

// --- Stations: end and focus of each -----------------------------------------------------
static bool checkStations(const TransitionManipulator& m) {
  return !m.getStations().empty();
}
static bool writeStations(osgDB::OutputStream& os, const TransitionManipulator& m) {
  const std::vector<TransitionManipulator::Station>& stations = m.getStations();
  os.writeSize(static_cast<unsigned int>(stations.size()));
  os << os.BEGIN_BRACKET << std::endl;
  for (const TransitionManipulator::Station& station : stations)
    os << station.end << station.focus << std::endl;
  os << os.END_BRACKET << std::endl;
  return true;
}
static bool readStations(osgDB::InputStream& is, TransitionManipulator& m) {
  const unsigned int count = is.readSize();
  if (count > (1u << 20)) {
    OSG_WARN << "osgCamCtl::TransitionManipulator: " << count << " stations: corrupt file"
             << std::endl;
    return false;
  }
  std::vector<TransitionManipulator::Station> stations(count);
  is >> is.BEGIN_BRACKET;
  for (TransitionManipulator::Station& station : stations) is >> station.end >> station.focus;
  is >> is.END_BRACKET;
  return osgCamCtl::serializers::applyOrWarn("osgCamCtl::TransitionManipulator",
                                             [&] { m.setStations(stations); });
}

REGISTER_OBJECT_WRAPPER(osgCamCtl_TransitionManipulator, new osgCamCtl::TransitionManipulator,
                        osgCamCtl::TransitionManipulator,
                        "osg::Object osgCamCtl::TransitionManipulator") {
  ADD_USER_SERIALIZER(MaxSpeed);
  ADD_USER_SERIALIZER(MaxAcceleration);
  ADD_USER_SERIALIZER(TurnRate);
  ADD_USER_SERIALIZER(UpAxis);
  ADD_USER_SERIALIZER(CameraRadius);
  ADD_USER_SERIALIZER(Alpha);
  ADD_BOOL_SERIALIZER(Refine, true);
  ADD_USER_SERIALIZER(OcclusionMapSize);
  ADD_INT_SERIALIZER(StationKey, TransitionManipulator::kDefaultStationKey);
  ADD_BOOL_SERIALIZER(HighlightPath, false);
  ADD_USER_SERIALIZER(Stations);
}
