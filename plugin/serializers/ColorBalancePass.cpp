// Object wrapper of osgCamCtl::ColorBalancePass: the correspondences (source and target
// CIE Lab), the kernel (shape, ε, α), the cluster radius, the blend factor, the mode and
// the LUT size. The field is re-solved from them when the file is read, so a written and
// re-read pass balances exactly as the original.
#include <osgCamCtl/ColorBalancePass.h>
#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>

#include <charconv>
#include <string>
#include <system_error>
#include <vector>

#include "camctl/Error.h"

using osgCamCtl::ColorBalancePass;

namespace {

template <typename Apply>
bool applyOrWarn(Apply apply) {
  try {
    apply();
  } catch (const camctl::Error& error) {
    OSG_WARN << "osgCamCtl::ColorBalancePass: " << error.what() << std::endl;
    return false;
  }
  return true;
}

// Reals go into .osgt files as their shortest round-trip text (std::to_chars) and are read
// back with std::from_chars: osgDB's own ASCII reader is not correctly rounded, and the
// field is re-solved from these numbers. .osgb files hold the binary doubles.
void writeReal(osgDB::OutputStream& os, double value) {
  if (os.isBinary()) {
    os << value;
    return;
  }
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  os << std::string(text, result.ptr);
}

double readReal(osgDB::InputStream& is) {
  double value = 0.0;
  if (is.isBinary()) {
    is >> value;
    return value;
  }
  std::string text;
  is >> text;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) {
    OSG_WARN << "osgCamCtl::ColorBalancePass: '" << text << "' is not a number" << std::endl;
    is.throwException("ColorBalancePass: malformed number");
  }
  return value;
}

void writeVector(osgDB::OutputStream& os, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) writeReal(os, v[i]);
}

void readVector(osgDB::InputStream& is, Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) v[i] = readReal(is);
}

}  // namespace

static bool checkCorrespondences(const ColorBalancePass& pass) {
  return !pass.getCorrespondences().empty();
}
static bool writeCorrespondences(osgDB::OutputStream& os, const ColorBalancePass& pass) {
  const std::vector<camctl::ColorCorrespondence>& pairs = pass.getCorrespondences();
  os.writeSize(static_cast<unsigned int>(pairs.size()));
  os << os.BEGIN_BRACKET << std::endl;
  for (const camctl::ColorCorrespondence& pair : pairs) {
    writeVector(os, pair.source);
    writeVector(os, pair.target);
    os << std::endl;
  }
  os << os.END_BRACKET << std::endl;
  return true;
}
static bool readCorrespondences(osgDB::InputStream& is, ColorBalancePass& pass) {
  const unsigned int count = is.readSize();
  std::vector<camctl::ColorCorrespondence> pairs(count);
  is >> is.BEGIN_BRACKET;
  for (camctl::ColorCorrespondence& pair : pairs) {
    readVector(is, pair.source);
    readVector(is, pair.target);
    if (is.getException()) return false;
  }
  is >> is.END_BRACKET;
  return applyOrWarn([&] { pass.setCorrespondences(pairs); });
}

static bool checkKernel(const ColorBalancePass&) {
  return true;
}
static bool writeKernel(osgDB::OutputStream& os, const ColorBalancePass& pass) {
  const camctl::RbfKernel& kernel = pass.getKernel();
  os << std::string(camctl::RbfKernel::shapeName(kernel.shape()));
  writeReal(os, kernel.epsilon());
  writeReal(os, kernel.alpha());
  os << std::endl;
  return true;
}
static bool readKernel(osgDB::InputStream& is, ColorBalancePass& pass) {
  std::string shape;
  is >> shape;
  const double epsilon = readReal(is);
  const double alpha = readReal(is);
  if (is.getException()) return false;
  return applyOrWarn([&] {
    pass.setKernel(camctl::RbfKernel(camctl::RbfKernel::parseShape(shape), epsilon, alpha));
  });
}

static bool checkClusterRadius(const ColorBalancePass& pass) {
  return pass.getClusterRadius() != 1.0;
}
static bool writeClusterRadius(osgDB::OutputStream& os, const ColorBalancePass& pass) {
  writeReal(os, pass.getClusterRadius());
  os << std::endl;
  return true;
}
static bool readClusterRadius(osgDB::InputStream& is, ColorBalancePass& pass) {
  const double radius = readReal(is);
  if (is.getException()) return false;
  return applyOrWarn([&] { pass.setClusterRadius(radius); });
}

static bool checkBlend(const ColorBalancePass& pass) {
  return pass.getBlend() != 1.0f;
}
static bool writeBlend(osgDB::OutputStream& os, const ColorBalancePass& pass) {
  os << pass.getBlend() << std::endl;
  return true;
}
static bool readBlend(osgDB::InputStream& is, ColorBalancePass& pass) {
  float blend = 1.0f;
  is >> blend;
  return applyOrWarn([&] { pass.setBlend(blend); });
}

static bool checkLutSize(const ColorBalancePass& pass) {
  return pass.getLutSize() != ColorBalancePass::kDefaultLutSize;
}
static bool writeLutSize(osgDB::OutputStream& os, const ColorBalancePass& pass) {
  os << pass.getLutSize() << std::endl;
  return true;
}
static bool readLutSize(osgDB::InputStream& is, ColorBalancePass& pass) {
  int size = ColorBalancePass::kDefaultLutSize;
  is >> size;
  return applyOrWarn([&] { pass.setLutSize(size); });
}

// The kernel and the cluster radius come first, so that reading the correspondences
// solves the field with its final settings.
REGISTER_OBJECT_WRAPPER(osgCamCtl_ColorBalancePass, new osgCamCtl::ColorBalancePass,
                        osgCamCtl::ColorBalancePass,
                        "osg::Object osg::Node osg::Group osgCamCtl::ColorBalancePass") {
  ADD_USER_SERIALIZER(Kernel);
  ADD_USER_SERIALIZER(ClusterRadius);
  ADD_USER_SERIALIZER(Correspondences);
  ADD_USER_SERIALIZER(Blend);
  BEGIN_ENUM_SERIALIZER(Mode, Field);
  ADD_ENUM_VALUE(Field);
  ADD_ENUM_VALUE(Lut3d);
  END_ENUM_SERIALIZER();
  ADD_USER_SERIALIZER(LutSize);
}
