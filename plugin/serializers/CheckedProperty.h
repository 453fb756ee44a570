#pragma once
// Serializer properties whose setters validate (throw camctl::Error or std::exception):
// the value is read into a local and set through the setter. A rejected value is reported
// with OSG_WARN and the object keeps its previous value; the value was consumed either way,
// so the rest of the file still loads. Used by the manipulator wrappers.
#include <osg/Notify>
#include <osgDB/InputStream>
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
