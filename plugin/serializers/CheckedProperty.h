#pragma once
// Serializer properties whose setters validate (throw camctl::Error or std::exception):
// the value is read into a local and set through the setter. A rejected value is reported
// with OSG_WARN and the object keeps its previous value; the value was consumed either way,
// so the rest of the file still loads. Used by the manipulator wrappers.
//
// Include it first in a manipulator wrapper: osg::Object is a virtual base of the osgGA
// manipulators, so the wrappers cast with dynamic_cast, defined before osgDB's headers (as in
// OSG's own osgGA wrappers).
#undef OBJECT_CAST
#define OBJECT_CAST dynamic_cast

#include <osg/Notify>
#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>

#include <exception>

namespace osgCamCtl::serializers {

template <typename Apply>
bool applyOrWarn(const char* className, Apply apply) {
  try {
    apply();
  } catch (const std::exception& error) {
    OSG_WARN << className << ": " << error.what() << std::endl;
  }
  return true;
}

}  // namespace osgCamCtl::serializers

// check/read/write functions for ADD_USER_SERIALIZER(NAME) of CLASS's set/getNAME.
#define CAMCTL_CHECKED_PROPERTY(CLASS, NAME, TYPE)                                                 \
  static bool check##NAME(const CLASS&) {                                                          \
    return true;                                                                                   \
  }                                                                                                \
  static bool read##NAME(osgDB::InputStream& is, CLASS& m) {                                       \
    TYPE value{};                                                                                  \
    is >> value;                                                                                   \
    return osgCamCtl::serializers::applyOrWarn("osgCamCtl::" #CLASS, [&] { m.set##NAME(value); }); \
  }                                                                                                \
  static bool write##NAME(osgDB::OutputStream& os, const CLASS& m) {                               \
    os << m.get##NAME() << std::endl;                                                              \
    return true;                                                                                   \
  }

// The checked properties of osgCamCtl::PlannedCameraManipulator's motion settings (MaxSpeed,
// TurnRate, CameraRadius; thesis ch. 3 §2.1, §2.3) for CLASS's wrapper, which adds them with
// ADD_USER_SERIALIZER at its own places in the file (the order of existing files).
#define CAMCTL_PLANNED_CAMERA_PROPERTIES(CLASS)    \
  CAMCTL_CHECKED_PROPERTY(CLASS, MaxSpeed, double) \
  CAMCTL_CHECKED_PROPERTY(CLASS, TurnRate, double) \
  CAMCTL_CHECKED_PROPERTY(CLASS, CameraRadius, float)
