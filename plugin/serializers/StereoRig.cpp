// Object wrapper of osgCamCtl::StereoRig: every user-facing setting (display, target
// range and its key frames, controller, scene depth, labels, output). The rig's children
// are written by the osg::Group wrapper; its internal cameras are not scene children.
#include <osgCamCtl/StereoRig.h>
#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>

#include <cmath>
#include <limits>
#include <string>

#include "camctl/Error.h"

namespace {

using osgCamCtl::StereoRig;

// Presets keep their name (Display::name must outlive the display: only literals).
camctl::Display displayNamed(const std::string& name) {
  for (const camctl::Display& preset :
       {camctl::Display::tv(), camctl::Display::pc(), camctl::Display::nintendo3ds()})
    if (name == preset.name) return preset;
  return camctl::Display{};
}

}  // namespace

static bool checkDisplay(const StereoRig&) {
  return true;
}
static bool writeDisplay(osgDB::OutputStream& os, const StereoRig& rig) {
  const camctl::Display& d = rig.getDisplay();
  os.writeWrappedString(std::string(d.name));
  os << d.screenWidth << d.viewerDistance << d.eyeSeparation << d.pixelWidth << d.comfortRange.near
     << d.comfortRange.far << std::endl;
  return true;
}
static bool readDisplay(osgDB::InputStream& is, StereoRig& rig) {
  std::string name;
  is.readWrappedString(name);
  camctl::Display d = displayNamed(name);
  is >> d.screenWidth >> d.viewerDistance >> d.eyeSeparation >> d.pixelWidth >>
      d.comfortRange.near >> d.comfortRange.far;
  try {
    rig.setDisplay(d);
  } catch (const camctl::Error& error) {
    OSG_WARN << "osgCamCtl::StereoRig: " << error.what() << std::endl;
    return false;
  }
  return true;
}

static bool checkTargetRange(const StereoRig&) {
  return true;
}
static bool writeTargetRange(osgDB::OutputStream& os, const StereoRig& rig) {
  os << rig.getTargetRange().near << rig.getTargetRange().far << std::endl;
  return true;
}
static bool readTargetRange(osgDB::InputStream& is, StereoRig& rig) {
  camctl::DepthRange range;
  is >> range.near >> range.far;
  try {
    rig.setTargetRange(range);
  } catch (const camctl::Error& error) {
    OSG_WARN << "osgCamCtl::StereoRig: " << error.what() << std::endl;
    return false;
  }
  return true;
}

static bool checkInitialParameters(const StereoRig& rig) {
  return rig.getInitialParameters().has_value();
}
static bool writeInitialParameters(osgDB::OutputStream& os, const StereoRig& rig) {
  os << rig.getInitialParameters()->interaxial << rig.getInitialParameters()->convergence
     << std::endl;
  return true;
}
static bool readInitialParameters(osgDB::InputStream& is, StereoRig& rig) {
  double interaxial = 0.0, convergence = 0.0;
  is >> interaxial >> convergence;
  try {
    rig.setInitialParameters(interaxial, convergence);
  } catch (const camctl::Error& error) {
    OSG_WARN << "osgCamCtl::StereoRig: " << error.what() << std::endl;
    return false;
  }
  return true;
}

static bool checkSceneRange(const StereoRig& rig) {
  return rig.getSceneRange().has_value();
}
static bool writeSceneRange(osgDB::OutputStream& os, const StereoRig& rig) {
  os << rig.getSceneRange()->near << rig.getSceneRange()->far << std::endl;
  return true;
}
static bool readSceneRange(osgDB::InputStream& is, StereoRig& rig) {
  camctl::DepthRange range;
  is >> range.near >> range.far;
  try {
    rig.setSceneRange(range);
  } catch (const camctl::Error& error) {
    OSG_WARN << "osgCamCtl::StereoRig: " << error.what() << std::endl;
    return false;
  }
  return true;
}

static bool checkLabels(const StereoRig& rig) {
  return !rig.getLabels().empty();
}
static bool writeLabels(osgDB::OutputStream& os, const StereoRig& rig) {
  os.writeSize(rig.getLabels().size());
  os << os.BEGIN_BRACKET << std::endl;
  for (const StereoRig::Label& label : rig.getLabels())
    os << label.nodeMask << label.targetRange.near << label.targetRange.far << label.weight
       << std::endl;
  os << os.END_BRACKET << std::endl;
  return true;
}
static bool readLabels(osgDB::InputStream& is, StereoRig& rig) {
  const unsigned int count = is.readSize();
  is >> is.BEGIN_BRACKET;
  rig.clearLabels();
  bool ok = true;
  for (unsigned int i = 0; i < count; ++i) {
    StereoRig::Label label;
    is >> label.nodeMask >> label.targetRange.near >> label.targetRange.far >> label.weight;
    try {
      rig.addLabel(label.nodeMask, label.targetRange, label.weight);
    } catch (const camctl::Error& error) {
      OSG_WARN << "osgCamCtl::StereoRig: " << error.what() << std::endl;
      ok = false;
    }
  }
  is >> is.END_BRACKET;
  return ok;
}

static bool checkVelocity(const StereoRig&) {
  return true;
}
static bool writeVelocity(osgDB::OutputStream& os, const StereoRig& rig) {
  // +infinity (per-frame solution) is written as -1: streams do not read "inf" back.
  os << (std::isfinite(rig.getVelocity()) ? rig.getVelocity() : -1.0) << std::endl;
  return true;
}
static bool readVelocity(osgDB::InputStream& is, StereoRig& rig) {
  double velocity = 0.0;
  is >> velocity;
  try {
    rig.setVelocity(velocity < 0.0 ? std::numeric_limits<double>::infinity() : velocity);
  } catch (const camctl::Error& error) {
    OSG_WARN << "osgCamCtl::StereoRig: " << error.what() << std::endl;
    return false;
  }
  return true;
}

static bool checkEnvironmentWeight(const StereoRig& rig) {
  return rig.getEnvironmentWeight() != 1.0;
}
static bool writeEnvironmentWeight(osgDB::OutputStream& os, const StereoRig& rig) {
  os << rig.getEnvironmentWeight() << std::endl;
  return true;
}
static bool readEnvironmentWeight(osgDB::InputStream& is, StereoRig& rig) {
  double weight = 1.0;
  is >> weight;
  try {
    rig.setEnvironmentWeight(weight);
  } catch (const camctl::Error& error) {
    OSG_WARN << "osgCamCtl::StereoRig: " << error.what() << std::endl;
    return false;
  }
  return true;
}

REGISTER_OBJECT_WRAPPER(osgCamCtl_StereoRig, new osgCamCtl::StereoRig, osgCamCtl::StereoRig,
                        "osg::Object osg::Node osg::Group osgCamCtl::StereoRig") {
  ADD_USER_SERIALIZER(Display);
  ADD_USER_SERIALIZER(TargetRange);
  ADD_OBJECT_SERIALIZER(TargetRangeTrack, osgCamCtl::TargetRangeTrack, NULL);
  ADD_USER_SERIALIZER(Velocity);
  BEGIN_ENUM_SERIALIZER(Adaptation, Adaptive);
  ADD_ENUM_VALUE(Adaptive);
  ADD_ENUM_VALUE(FailSafe);
  END_ENUM_SERIALIZER();
  ADD_USER_SERIALIZER(InitialParameters);
  ADD_USER_SERIALIZER(SceneRange);
  ADD_OBJECT_SERIALIZER(DepthRangePass, osgCamCtl::DepthRangePass, NULL);
  ADD_USER_SERIALIZER(Labels);
  ADD_USER_SERIALIZER(EnvironmentWeight);
  BEGIN_ENUM_SERIALIZER(Output, Anaglyph);
  ADD_ENUM_VALUE(Anaglyph);
  ADD_ENUM_VALUE(SideBySide);
  ADD_ENUM_VALUE(TopBottom);
  ADD_ENUM_VALUE(Separate);
  END_ENUM_SERIALIZER();
  BEGIN_ENUM_SERIALIZER(Computation, CpuReadback);
  ADD_ENUM_VALUE(CpuReadback);
  ADD_ENUM_VALUE(GpuResident);
  ADD_ENUM_VALUE(Fixed);
  ADD_ENUM_VALUE(CpuPreviousFrame);
  END_ENUM_SERIALIZER();
  ADD_BOOL_SERIALIZER(GpuTextured, false);
  ADD_BOOL_SERIALIZER(ReadBackEyes, false);
  ADD_BOOL_SERIALIZER(ReadBackParameters, false);
}
