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
#include <string>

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

// A user serializer for a renamed property: written under its new name; read under the
// new or the old one (.osgt files written before the rename still load). The binary
// layout (.osgb) has no names and is the same as a plain user serializer's.
template <typename C>
class RenamedUserSerializer : public osgDB::UserSerializer<C> {
 public:
  RenamedUserSerializer(const char* name, const char* oldName,
                        typename osgDB::UserSerializer<C>::Checker checker,
                        typename osgDB::UserSerializer<C>::Reader reader,
                        typename osgDB::UserSerializer<C>::Writer writer)
      : osgDB::UserSerializer<C>(name, checker, reader, writer), _oldName(oldName) {}

  bool read(osgDB::InputStream& is, osg::Object& obj) override {
    C& object = OBJECT_CAST<C&>(obj);
    if (is.isBinary()) {
      bool present = false;
      is >> present;
      if (!present) return true;
    } else if (!is.matchString(this->_name) && !is.matchString(_oldName)) {
      return true;
    }
    return (*this->_reader)(is, object);
  }

 private:
  std::string _oldName;
};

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

// ADD_USER_SERIALIZER(NAME) for a property that was called OLD_NAME in earlier files.
#define CAMCTL_ADD_RENAMED_SERIALIZER(NAME, OLD_NAME)                                    \
  wrapper->addSerializer(new osgCamCtl::serializers::RenamedUserSerializer<MyClass>(     \
                             #NAME, #OLD_NAME, &check##NAME, &read##NAME, &write##NAME), \
                         osgDB::BaseSerializer::RW_USER)
