// Object wrapper of osgCamCtl::FollowManipulator (thesis ch. 3 §4.2, §3.4): the local
// ray-cast model (distance, elevation), the motion (max speed, turn rate), the planner's
// clearance (camera radius), the jump threshold and the risk prediction (on/off, c, p_p).
// FollowDistance and RiskLookahead were Distance and RiskC before; files with the old
// names still load.
// The roadmap, collision scene, occlusion-map source and tracked node are run-time
// connections and are not written. A bad value read back is reported with OSG_WARN
// (camctl's message) and left at its default; the rest of the object still loads.
#include "CheckedProperty.h"  // first: the wrapper's dynamic_cast

#include <osgCamCtl/FollowManipulator.h>

using osgCamCtl::FollowManipulator;

CAMCTL_PLANNED_CAMERA_PROPERTIES(FollowManipulator)
CAMCTL_CHECKED_PROPERTY(FollowManipulator, FollowDistance, double)
CAMCTL_CHECKED_PROPERTY(FollowManipulator, Elevation, double)
CAMCTL_CHECKED_PROPERTY(FollowManipulator, JumpThreshold, double)
CAMCTL_CHECKED_PROPERTY(FollowManipulator, RiskLookahead, float)
CAMCTL_CHECKED_PROPERTY(FollowManipulator, RiskThreshold, float)

REGISTER_OBJECT_WRAPPER(osgCamCtl_FollowManipulator, new osgCamCtl::FollowManipulator,
                        osgCamCtl::FollowManipulator, "osg::Object osgCamCtl::FollowManipulator") {
  CAMCTL_ADD_RENAMED_SERIALIZER(FollowDistance, Distance);
  ADD_USER_SERIALIZER(Elevation);
  ADD_USER_SERIALIZER(MaxSpeed);
  ADD_USER_SERIALIZER(CameraRadius);
  ADD_USER_SERIALIZER(JumpThreshold);
  ADD_USER_SERIALIZER(TurnRate);
  ADD_BOOL_SERIALIZER(RiskPrediction, false);
  CAMCTL_ADD_RENAMED_SERIALIZER(RiskLookahead, RiskC);
  ADD_USER_SERIALIZER(RiskThreshold);
}
