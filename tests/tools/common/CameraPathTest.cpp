#include "common/CameraPath.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "camctl/Error.h"

using camctl::view::CameraPath;

namespace {

osg::Vec3d eyeOf(const osg::Matrixd& view) {
  return osg::Matrixd::inverse(view).getTrans();
}

// Direction the camera looks along (its -z axis in world coordinates).
osg::Vec3d forwardOf(const osg::Matrixd& view) {
  osg::Vec3d f = osg::Matrixd::transform3x3(view, osg::Vec3d(0, 0, -1));
  f.normalize();
  return f;
}

void expectNear(const osg::Vec3d& a, const osg::Vec3d& b, double tolerance = 1e-9) {
  EXPECT_NEAR(a.x(), b.x(), tolerance);
  EXPECT_NEAR(a.y(), b.y(), tolerance);
  EXPECT_NEAR(a.z(), b.z(), tolerance);
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(CameraPath, HomeLooksAlongYAndFitsTheSphere) {
  const osg::BoundingSphere bound(osg::Vec3d(1, 2, 3), 2.0);
  const auto home = CameraPath::home(bound, 30.0, 16.0 / 9.0);
  expectNear(home.center, osg::Vec3d(1, 2, 3));
  expectNear(home.up, osg::Vec3d(0, 0, 1));
  // Landscape: the vertical half angle (15°) is the smaller one.
  expectNear(home.eye, osg::Vec3d(1, 2 - 2.0 / std::sin(15.0 * M_PI / 180.0), 3));
  // Portrait: the horizontal one is.
  const double halfH = std::atan(std::tan(15.0 * M_PI / 180.0) * 0.5);
  expectNear(CameraPath::home(bound, 30.0, 0.5).eye, osg::Vec3d(1, 2 - 2.0 / std::sin(halfH), 3));
}

TEST(CameraPath, OrbitGoesOnceAroundAtConstantDistance) {
  const osg::BoundingSphere bound(osg::Vec3d(0, 0, 1), 1.0);
  const CameraPath orbit = CameraPath::orbit(bound, 30.0, 1.0);
  const int frames = 8;
  const double distance = (eyeOf(orbit.viewMatrix(0, frames)) - bound.center()).length();
  for (int i = 0; i < frames; ++i) {
    const osg::Vec3d eye = eyeOf(orbit.viewMatrix(i, frames));
    EXPECT_NEAR((eye - bound.center()).length(), distance, 1e-9);
    EXPECT_GT(eye.z(), bound.center().z());  // raised above the center
    osg::Vec3d toCenter = bound.center() - eye;
    toCenter.normalize();
    expectNear(forwardOf(orbit.viewMatrix(i, frames)), toCenter, 1e-6);
  }
  // Frame 0 is in the home direction (-y); a quarter turn later the camera is at +x.
  EXPECT_LT(eyeOf(orbit.viewMatrix(0, frames)).y(), -0.5 * distance);
  EXPECT_GT(eyeOf(orbit.viewMatrix(2, frames)).x(), 0.5 * distance);
}

TEST(CameraPath, AnimationIsSampledEvenlyIncludingBothEnds) {
  const std::string file =
      writeFile("camctl_view_camerapath.path",
                "# a slide along x\n\n0 0 0 0 0 0 0 1\n  2\t4 0 0 0 0 0 1\n");  // identity rotation
  const CameraPath path = CameraPath::animation(CameraPath::readAnimationPath(file));
  expectNear(eyeOf(path.viewMatrix(0, 3)), osg::Vec3d(0, 0, 0));
  expectNear(eyeOf(path.viewMatrix(1, 3)), osg::Vec3d(2, 0, 0));
  expectNear(eyeOf(path.viewMatrix(2, 3)), osg::Vec3d(4, 0, 0));  // not wrapped to the start
  expectNear(forwardOf(path.viewMatrix(1, 3)), osg::Vec3d(0, 0, -1));
  expectNear(eyeOf(path.viewMatrix(0, 1)), osg::Vec3d(0, 0, 0));
  std::remove(file.c_str());
}

TEST(CameraPath, RejectsMalformedPathsWithTheLine) {
  const std::string file = writeFile("camctl_view_bad.path", "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 x\n");
  try {
    CameraPath::readAnimationPath(file);
    FAIL();
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'" + file + "': line 2:"), std::string::npos) << e.what();
  }
  std::remove(file.c_str());
}

TEST(CameraPath, FixedRejectsDegenerateCameras) {
  EXPECT_THROW(CameraPath::fixed({{1, 1, 1}, {1, 1, 1}, {0, 0, 1}}), camctl::Error);
  EXPECT_THROW(CameraPath::fixed({{0, 0, 0}, {0, 0, -1}, {0, 0, 1}}), camctl::Error);
  EXPECT_THROW(CameraPath::fixed({{0, 0, 0}, {0, 1, 0}, {0, 0, 0}}), camctl::Error);
  const CameraPath fixed = CameraPath::fixed({{0, -5, 0}, {0, 0, 0}, {0, 0, 1}});
  expectNear(eyeOf(fixed.viewMatrix(3, 10)), osg::Vec3d(0, -5, 0));
  expectNear(forwardOf(fixed.viewMatrix(3, 10)), osg::Vec3d(0, 1, 0));
}

namespace {

std::string pathError(const std::string& text) {
  std::istringstream in(text);
  try {
    CameraPath::parseAnimationPath(in, "p.path");
  } catch (const camctl::Error& e) {
    return e.what();
  }
  return "<accepted>";
}

}  // namespace

// One case per corruption class of a recorded path, read from memory.
TEST(CameraPath, HostilePathsAreNamedByClass) {
  const std::string file = "cannot read camera path 'p.path': ";
  EXPECT_EQ(pathError(""), file + "no control points");
  EXPECT_EQ(pathError("# only a comment\n\n"), file + "no control points");
  const std::string expected = "expected 8 numbers 'time x y z qx qy qz qw'";
  EXPECT_EQ(pathError("0 0 0 0 0 0 0 1\n1 0 0 0 0 0"), file + "line 2: " + expected);  // truncated
  EXPECT_EQ(pathError("0 0 0 0 0 0 0 1 9\n"), file + "line 1: " + expected);
  for (const char* number : {"nan", "inf", "-inf", "1e999", "0x10", "1,5"})
    EXPECT_EQ(pathError(std::string("0 0 0 0 0 0 0 ") + number + "\n"),
              file + "line 1: " + expected)
        << number;
  EXPECT_EQ(pathError("1 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n"),
            file + "line 2: time 1 does not increase");
  EXPECT_EQ(pathError("1 0 0 0 0 0 0 1\n-5 0 0 0 0 0 0 1\n"),
            file + "line 2: time -5 does not increase");
  EXPECT_EQ(pathError("0 0 0 0 0 0 0 0\n"), file + "line 1: the rotation quaternion is zero");
  // Huge components: finite, but their length overflows (normalizing would give NaN).
  EXPECT_EQ(pathError("0 0 0 0 1e300 1e300 0 1\n"),
            file + "line 1: the rotation quaternion is too large");
  EXPECT_EQ(pathError("0 1 2 3 0 0 0 2"), "<accepted>");  // no final newline needed
}
