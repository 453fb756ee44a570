// Object wrapper of osgCamCtl::SpectatorManipulator (thesis ch. 3 §4.3): the follow
// camera's settings (through the osgCamCtl::FollowManipulator wrapper it inherits) and the
// switch key. The targets are run-time connections (observed nodes) and are not written.
//
// osg::Object is a virtual base of the osgGA manipulators: the wrapper casts with
// dynamic_cast, defined before osgDB's headers (as in OSG's own osgGA wrappers).
#undef OBJECT_CAST
#define OBJECT_CAST dynamic_cast

#include <osgCamCtl/SpectatorManipulator.h>
#include <osgDB/ObjectWrapper>

REGISTER_OBJECT_WRAPPER(
    osgCamCtl_SpectatorManipulator, new osgCamCtl::SpectatorManipulator,
    osgCamCtl::SpectatorManipulator,
    "osg::Object osgCamCtl::FollowManipulator osgCamCtl::SpectatorManipulator") {
  ADD_INT_SERIALIZER(SwitchKey, osgCamCtl::SpectatorManipulator::kDefaultSwitchKey);
}
