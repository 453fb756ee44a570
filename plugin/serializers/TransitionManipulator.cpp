// Object wrapper of osgCamCtl::TransitionManipulator: the motion model (max speed,
// acceleration, turn rate, up axis), the planner's parameters (camera radius, α of ch. 3
// eq. 1, refinement on/off, occlusion-map size) and the stations with their key. The
// roadmap and the occlusion-map source are run-time connections and are not written.
// A bad value read back is reported with OSG_WARN (camctl's message) and left at its
// default; the rest of the object still loads.
//
// osg::Object is a virtual base of the osgGA manipulators: the wrapper casts with
// dynamic_cast, defined before osgDB's headers (as in OSG's own osgGA wrappers).
#undef OBJECT_CAST
#define OBJECT_CAST dynamic_cast

#include <osgCamCtl/TransitionManipulator.h>
#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>

#include <exception>
#include <vector>

using osgCamCtl::TransitionManipulator;

namespace {

// The value was consumed either way: a rejected one is reported and the object keeps
// its default, so the rest of the file still loads.
template <typename Apply>
bool applyOrWarn(Apply apply) {
  try {
    apply();
  } catch (const std::exception& error) {
    OSG_WARN << "osgCamCtl::TransitionManipulator: " << error.what() << std::endl;
  }
  return true;
}

}  // namespace

// A property whose setter validates: read into a local, set through the setter.
#define CAMCTL_CHECKED_PROPERTY(NAME, TYPE)                                          \
  static bool check##NAME(const TransitionManipulator&) {                            \
    return true;                                                                     \
  }                                                                                  \
  static bool read##NAME(osgDB::InputStream& is, TransitionManipulator& m) {         \
    TYPE value{};                                                                    \
    is >> value;                                                                     \
    return applyOrWarn([&] { m.set##NAME(value); });                                 \
  }                                                                                  \
  static bool write##NAME(osgDB::OutputStream& os, const TransitionManipulator& m) { \
    os << m.get##NAME() << std::endl;                                                \
    return true;                                                                     \
  }

CAMCTL_CHECKED_PROPERTY(MaxSpeed, double)
CAMCTL_CHECKED_PROPERTY(MaxAcceleration, double)
CAMCTL_CHECKED_PROPERTY(TurnRate, double)
CAMCTL_CHECKED_PROPERTY(CameraRadius, float)
CAMCTL_CHECKED_PROPERTY(Alpha, float)
CAMCTL_CHECKED_PROPERTY(OcclusionMapSize, int)
CAMCTL_CHECKED_PROPERTY(UpAxis, osg::Vec3d)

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
  return applyOrWarn([&] { m.setStations(stations); });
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
