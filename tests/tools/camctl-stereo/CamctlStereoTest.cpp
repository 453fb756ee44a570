// Runs the real camctl-stereo binary and checks its numbers against the core functions
// (ch. 4 Table 1 office monitor, Table 2 presets) and that every bad input gives exit
// status 2 and one line on stderr naming it.
#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "ToolProcess.h"
#include "camctl/stereo/Display.h"
#include "camctl/stereo/Retarget.h"
#include "camctl/stereo/SolveStereo.h"
#include "camctl/stereo/StereoGeometry.h"

namespace fs = std::filesystem;

namespace {

using camctl::DepthRange;
using camctl_test::ToolResult;

constexpr double kDegrees = std::numbers::pi / 180.0;

// Each run's output in a folder of its own, removed again.
ToolResult runStereo(const std::vector<std::string>& args) {
  const fs::path logs =
      fs::temp_directory_path() / ("camctl_stereo_test_" + std::to_string(getpid()));
  fs::create_directories(logs);
  ToolResult result = camctl_test::runTool(CAMCTL_STEREO, args, logs);
  fs::remove_all(logs);
  return result;
}

// "name: value ..." lines of stdout -> the first number after each name.
std::map<std::string, double> values(const std::string& out) {
  std::map<std::string, double> result;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(": ");
    if (colon == std::string::npos) continue;
    std::string rest = line.substr(colon + 2);
    if (!rest.empty() && rest[0] == '[') rest = rest.substr(1);
    char* end = nullptr;
    const double value = std::strtod(rest.c_str(), &end);
    if (end != rest.c_str()) result[line.substr(0, colon)] = value;
  }
  return result;
}

// "[a, b]" after "name: " -> the range.
DepthRange rangeOf(const std::string& out, const std::string& name) {
  const auto at = out.find(name + ": [");
  if (at == std::string::npos) return {std::nan(""), std::nan("")};
  DepthRange range;
  std::sscanf(out.c_str() + at + name.size() + 3, "%lf, %lf", &range.near, &range.far);
  return range;
}

void expectRelative(double actual, double expected, double tolerance = 1e-8) {
  EXPECT_NEAR(actual, expected, tolerance * std::max(1.0, std::abs(expected)));
}

// ch. 4 Table 1: the office monitor, α = 1.0472 rad (60°), f = 0.5.
const camctl::Display kOffice = camctl::Display::custom(50.0, 70.0, 6.5);
const camctl::VirtualCamera kOfficeCamera = camctl::VirtualCamera::horizontal(60.0 * kDegrees, 0.5);

// Every error path: exit 2, one line "camctl-stereo: ..." naming `input` and saying `what`.
void expectError(const std::vector<std::string>& args, const std::string& input,
                 const std::string& what) {
  const ToolResult run = runStereo(args);
  SCOPED_TRACE(::testing::PrintToString(args) + " stderr: " + run.err);
  EXPECT_EQ(run.status, 2);
  const std::vector<std::string> lines = run.errLines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("camctl-stereo: ", 0), 0u);
  EXPECT_NE(lines[0].find(input), std::string::npos) << "does not name '" << input << "'";
  EXPECT_NE(lines[0].find(what), std::string::npos) << "does not say '" << what << "'";
  EXPECT_TRUE(run.out.empty()) << run.out;
}

}  // namespace

TEST(CamctlStereo, SolvePrintsTheCoreSolutionForTheOfficeMonitor) {
  const DepthRange scene{50, 1000}, target{-8, 14};
  const ToolResult run = runStereo({"solve", "--display", "50,70,6.5", "--fov", "60", "--f", "0.5",
                                    "--scene-range", "50,1000", "--target-range", "-8,14"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(run.err.empty());
  const camctl::StereoGeometry geometry(kOffice, kOfficeCamera);
  const camctl::StereoParameters expected = camctl::solveStereo(geometry, scene, target);
  const auto v = values(run.out);
  expectRelative(v.at("b"), expected.interaxial);
  expectRelative(v.at("c_cvg"), expected.convergence);
  expectRelative(v.at("image shift h"), expected.imageShift);
  const DepthRange perceived = rangeOf(run.out, "perceived range");
  EXPECT_NEAR(perceived.near, -8.0, 1e-7);
  EXPECT_NEAR(perceived.far, 14.0, 1e-7);
}

TEST(CamctlStereo, SolveWithAPresetAndAVerticalFieldOfView) {
  // No --target-range: the preset's Table 2 range. b and c_cvg do not depend on f.
  const ToolResult run = runStereo({"solve", "--display", "tv", "--fovy", "30", "--aspect",
                                    "1.7777777777777777", "--scene-range", "2.5,300"});
  ASSERT_EQ(run.status, 0) << run.err;
  const camctl::StereoParameters expected = camctl::solveStereo(
      camctl::Display::tv(), camctl::VirtualCamera::vertical(30.0 * kDegrees, 16.0 / 9.0),
      {2.5, 300}, camctl::Display::tv().comfortRange);
  const auto v = values(run.out);
  expectRelative(v.at("b"), expected.interaxial);
  expectRelative(v.at("c_cvg"), expected.convergence);
  const DepthRange perceived = rangeOf(run.out, "perceived range");
  EXPECT_NEAR(perceived.near, -51.4, 1e-6);
  EXPECT_NEAR(perceived.far, 86.5, 1e-6);
  const ToolResult f4 = runStereo({"solve", "--display", "tv", "--fovy", "30", "--aspect",
                                   "1.7777777777777777", "--f", "4", "--scene-range", "2.5,300"});
  expectRelative(values(f4.out).at("b"), expected.interaxial);
}

TEST(CamctlStereo, RetargetReproducesTable2) {
  const std::vector<std::pair<std::string, camctl::Display>> displays = {
      {"tv", camctl::Display::tv()},
      {"pc", camctl::Display::pc()},
      {"3ds", camctl::Display::nintendo3ds()}};
  for (const auto& [fromName, from] : displays) {
    for (const auto& [toName, to] : displays) {
      const ToolResult run = runStereo({"retarget", "--from", fromName, "--to", toName});
      ASSERT_EQ(run.status, 0) << run.err;
      const DepthRange expected = camctl::retarget(from, to, from.comfortRange);
      const DepthRange got = rangeOf(run.out, "seen on " + std::string(to.name));
      SCOPED_TRACE(fromName + " -> " + toName + ": " + run.out);
      expectRelative(got.near, expected.near);
      expectRelative(got.far, expected.far);
    }
  }
  // The printed PC -> TV entry of Table 2: [-65.8, 164.7].
  const DepthRange pcToTv =
      rangeOf(runStereo({"retarget", "--from", "pc", "--to", "tv"}).out, "seen on TV");
  EXPECT_NEAR(pcToTv.near, -65.8, 0.05);
  EXPECT_NEAR(pcToTv.far, 164.7, 0.05);
  // An explicit range on a custom display.
  const ToolResult custom =
      runStereo({"retarget", "--from", "50,70,6.5", "--to", "pc", "--range", "-5,10"});
  ASSERT_EQ(custom.status, 0) << custom.err;
  const DepthRange expected = camctl::retarget(kOffice, camctl::Display::pc(), {-5, 10});
  expectRelative(rangeOf(custom.out, "seen on PC").near, expected.near);
  expectRelative(rangeOf(custom.out, "seen on PC").far, expected.far);
}

TEST(CamctlStereo, RetargetNamesDivergence) {
  // PC content at z2 = 70 on the TV (twice as wide): parallax 2 × 6.5 × 70 / 135 > d_e =
  // 6.5 (eq. 14, 4): the eyes diverge, no depth is perceived.
  const ToolResult run = runStereo({"retarget", "--from", "pc", "--to", "tv", "--range", "-8,70"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(std::isinf(rangeOf(run.out, "seen on TV").far)) << run.out;
  EXPECT_NE(run.out.find("diverges"), std::string::npos) << run.out;
}

TEST(CamctlStereo, MapPrintsDisparityParallaxAndDepthOfTheOfficeExample) {
  // Table 1: b = 2, c_cvg = 120.
  const ToolResult run = runStereo({"map", "--display", "50,70,6.5", "--fov", "60", "--f", "0.5",
                                    "--b", "2", "--cvg", "120", "--depth", "60,120,500"});
  ASSERT_EQ(run.status, 0) << run.err;
  const camctl::StereoGeometry geometry(kOffice, kOfficeCamera);
  const camctl::StereoParameters stereo = geometry.parameters(2.0, 120.0);
  const std::string header = "c\td\tp_cm\tz_cm\n";
  ASSERT_NE(run.out.find(header), std::string::npos) << run.out;
  std::istringstream in(run.out.substr(run.out.find(header) + header.size()));
  int rows = 0;
  for (double c, d, p, z; in >> c >> d >> p >> z; ++rows) {
    expectRelative(d, geometry.disparity(stereo, c));       // eq. 10
    expectRelative(p, geometry.parallax(stereo, c));        // eq. 4
    expectRelative(z, geometry.perceivedDepth(stereo, c));  // eq. 11
  }
  EXPECT_EQ(rows, 3) << run.out;
  EXPECT_NE(run.out.find("120\t0\t0\t0"), std::string::npos) << "zero parallax at c_cvg";
}

TEST(CamctlStereo, MapOnAPresetAlsoGivesPixels) {
  const ToolResult run = runStereo({"map", "--display", "pc", "--fovy", "30", "--aspect", "1.5",
                                    "--b", "0.1", "--cvg", "3", "--depth", "1"});
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string columns = "c\td\tp_cm\tp_px\tz_cm\n";
  const auto header = run.out.find(columns);
  ASSERT_NE(header, std::string::npos) << run.out;
  double c, d, p, pixels, z;
  ASSERT_EQ(std::sscanf(run.out.c_str() + header + columns.size(), "%lf %lf %lf %lf %lf", &c, &d,
                        &p, &pixels, &z),
            5);
  expectRelative(pixels, p / (50.0 / 1920.0));
  EXPECT_LT(z, 0.0);  // nearer than the convergence: in front of the screen
}

TEST(CamctlStereo, BadInputIsOneLineAndExitTwo) {
  const std::vector<std::string> solve = {"solve", "--fov", "60", "--scene-range", "1,100"};
  const auto with = [](std::vector<std::string> base, std::vector<std::string> extra) {
    base.insert(base.end(), extra.begin(), extra.end());
    return base;
  };
  expectError({}, "no command", "solve, retarget or map");
  expectError({"optimize"}, "'optimize'", "unknown command");
  expectError({"--bogus"}, "'--bogus'", "unknown option");
  // Viewing conditions: w_s, d_v, d_e must be > 0 and finite.
  expectError(with(solve, {"--display", "0,65,6.5"}), "'--display'", "w_s must be > 0");
  expectError(with(solve, {"--display", "50,-65,6.5"}), "'--display'", "d_v must be > 0");
  expectError(with(solve, {"--display", "50,65,0"}), "'--display'", "d_e must be > 0");
  expectError(with(solve, {"--display", "50,nan,6.5"}), "'--display'", "finite");
  expectError(with(solve, {"--display", "cinema"}), "'--display'", "expected tv, pc, 3ds");
  // Ranges: c1 < c2, c > 0, z1 < z2, z1 > -d_v, z2 short of the divergence limit, NaN.
  expectError({"solve", "--fov", "60", "--scene-range", "100,1"}, "'--scene-range'", "near < far");
  expectError({"solve", "--fov", "60", "--scene-range", "0,100"}, "'--scene-range'", "> 0");
  expectError({"solve", "--fov", "60", "--scene-range", "-1,100"}, "'--scene-range'", "> 0");
  expectError({"solve", "--fov", "60", "--scene-range", "1,nan"}, "'--scene-range'", "finite");
  expectError({"solve", "--fov", "60", "--scene-range", "1,inf"}, "'--scene-range'", "finite");
  expectError(with(solve, {"--target-range", "14,-8"}), "'--target-range'", "near < far");
  expectError(with(solve, {"--target-range", "-8,inf"}), "'--target-range'", "divergence limit");
  expectError(with(solve, {"--target-range", "nan,14"}), "'--target-range'", "finite");
  expectError(with(solve, {"--target-range", "-70,14"}), "'--target-range'", "z1 > -d_v = -65");
  expectError(with(solve, {"--display", "50,70,6.5"}), "'--target-range'", "custom display");
  // A target in front of the screen cannot hold a scene deeper than c2/c1 >= d1/d2.
  expectError(with(solve, {"--target-range", "-8,-4"}), "scene range [1, 100]", "no interaxial");
  // The camera.
  expectError({"solve", "--scene-range", "1,100"}, "'--fov'", "needed");
  expectError({"solve", "--fovy", "30", "--scene-range", "1,100"}, "'--fovy'", "'--aspect'");
  expectError(with(solve, {"--fovy", "30"}), "'--fovy'", "exclude");
  expectError({"solve", "--fov", "180", "--scene-range", "1,100"}, "'--fov'", "(0, 180)");
  expectError({"solve", "--fov", "0", "--scene-range", "1,100"}, "'--fov'", "(0, 180)");
  expectError(with(solve, {"--f", "-1"}), "'--f'", "> 0");
  expectError({"solve", "--fov", "60"}, "'--scene-range'", "needed");
  expectError(with(solve, {"--scene-range"}), "'--scene-range'", "needs a value");
  expectError(with(solve, {"extra"}), "'extra'", "unexpected argument");
  // retarget and map.
  expectError({"retarget", "--to", "tv"}, "'--from'", "needed");
  expectError({"retarget", "--from", "tv"}, "'--to'", "needed");
  expectError({"retarget", "--from", "pc", "--to", "tv", "--range", "-70,10"}, "'--range'",
              "z1 > -d_v");
  expectError({"map", "--fov", "60", "--cvg", "3", "--depth", "1"}, "'--b'", "needed");
  expectError({"map", "--fov", "60", "--b", "0", "--cvg", "3", "--depth", "1"}, "'--b'", "> 0");
  expectError({"map", "--fov", "60", "--b", "1", "--cvg", "nan", "--depth", "1"}, "'--cvg'",
              "finite");
  expectError({"map", "--fov", "60", "--b", "1", "--cvg", "3", "--depth", "2,0"}, "'--depth'",
              "> 0");
  expectError({"map", "--fov", "60", "--b", "1", "--cvg", "3"}, "'--depth'", "needed");
}

TEST(CamctlStereo, HelpGoesToStdout) {
  const ToolResult run = runStereo({"--help"});
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("usage: camctl-stereo"), std::string::npos);
  EXPECT_TRUE(run.err.empty());
}
