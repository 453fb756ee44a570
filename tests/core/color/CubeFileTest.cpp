#include "camctl/color/CubeFile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ColorTestData.h"
#include "camctl/Error.h"
#include "camctl/color/ColorField.h"

using camctl::ColorLut3d;
using Eigen::Vector3d;

namespace {

namespace fs = std::filesystem;

// A fresh directory under the build tree per test.
fs::path scratchDirectory(const std::string& name) {
  const fs::path directory = fs::path(CAMCTL_BINARY_DIR) / "test-output" / "color" / name;
  fs::remove_all(directory);
  fs::create_directories(directory);
  return directory;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A 2³ .cube body (8 data lines) with a header.
std::string smallCube(const std::string& header = "LUT_3D_SIZE 2\n") {
  return header +
         "0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
         "0 0 1\n1 0 1\n0 1 1\n1 1 1\n";
}

void expectMalformed(const std::string& text, const std::string& fragment) {
  try {
    camctl::parseCube(text, "test.cube");
    ADD_FAILURE() << "parsed, expected an error mentioning '" << fragment << "':\n" << text;
  } catch (const camctl::Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
    EXPECT_NE(message.find("test.cube"), std::string::npos) << message;
  }
}

}  // namespace

TEST(CubeFile, FormatsHeaderAndRedFastestTable) {
  ColorLut3d lut(2);
  lut.setNode(1, 0, 0, {0.5f, 0.25f, 0.125f});
  const std::string text = camctl::formatCube(lut, "my \"look\"");
  std::istringstream lines(text);
  std::vector<std::string> all;
  for (std::string line; std::getline(lines, line);) all.push_back(line);
  ASSERT_EQ(all.size(), 1u + 4u + 8u);
  EXPECT_EQ(all[0].front(), '#');
  EXPECT_EQ(all[1], "TITLE \"my look\"");
  EXPECT_EQ(all[2], "LUT_3D_SIZE 2");
  EXPECT_EQ(all[3], "DOMAIN_MIN 0 0 0");
  EXPECT_EQ(all[4], "DOMAIN_MAX 1 1 1");
  EXPECT_EQ(all[5], "0 0 0");
  EXPECT_EQ(all[6], "0.5 0.25 0.125");  // node (1, 0, 0): red varies fastest
  EXPECT_EQ(all[7], "0 1 0");           // node (0, 1, 0)
  EXPECT_EQ(all[12], "1 1 1");
}

TEST(CubeFile, RoundTripIsExact) {
  const fs::path directory = scratchDirectory("round-trip");
  const camctl::ColorField field(camctl::test::cameraLikeReferences(20, 90));
  for (int size : {17, 33}) {
    const ColorLut3d lut = ColorLut3d::bake(field, size);
    const fs::path path = directory / ("look" + std::to_string(size) + ".cube");
    camctl::writeCubeFile(path, lut, "camctl test");
    EXPECT_EQ(camctl::readCubeFile(path), lut);
  }
  // Domains other than the unit cube survive too.
  ColorLut3d wide(3, Vector3d(-0.25, 0, 0), Vector3d(1.5, 2, 1e-3));
  wide.setNode(2, 1, 0, {-1e-7f, 123.456f, 3.0e-12f});
  EXPECT_EQ(camctl::parseCube(camctl::formatCube(wide)), wide);
}

TEST(CubeFile, WritesAtomically) {
  const fs::path directory = scratchDirectory("atomic");
  const fs::path path = directory / "look.cube";
  camctl::writeCubeFile(path, ColorLut3d(2));
  camctl::writeCubeFile(path, ColorLut3d(3));  // replaces the old file
  EXPECT_EQ(camctl::readCubeFile(path).size(), 3);
  // Nothing but the finished file is left behind.
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(directory)) files.push_back(entry.path());
  EXPECT_EQ(files, std::vector<fs::path>{path});

  // An unwritable target fails with the path in the message and leaves nothing.
  const fs::path missing = directory / "no-such-dir" / "look.cube";
  try {
    camctl::writeCubeFile(missing, ColorLut3d(2));
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const camctl::Error& error) {
    EXPECT_NE(std::string(error.what()).find(missing.string()), std::string::npos) << error.what();
  }
  // A directory in the way of the rename: the temporary file is cleaned up.
  const fs::path blocked = directory / "blocked.cube";
  fs::create_directories(blocked / "child");
  EXPECT_THROW(camctl::writeCubeFile(blocked, ColorLut3d(2)), camctl::Error);
  files.clear();
  for (const auto& entry : fs::directory_iterator(directory)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<fs::path>{blocked, path}));
}

TEST(CubeFile, AcceptsCommentsBlankLinesCrlfAndResolveInputRange) {
  const std::string text =
      "# comment\r\n\r\nTITLE \"x\"\r\n  LUT_3D_SIZE 2  \r\n# another\r\n"
      "0 0 0\r\n1 0 0\r\n0 1 0\r\n1 1 0\r\n\r\n0 0 1\r\n1 0 1\r\n0 1 1\r\n+1 1 1e0";
  const ColorLut3d lut = camctl::parseCube(text);
  EXPECT_EQ(lut, ColorLut3d(2));
  const ColorLut3d ranged = camctl::parseCube(smallCube("LUT_3D_SIZE 2\nLUT_3D_INPUT_RANGE 0 4\n"));
  EXPECT_EQ(ranged.domainMax(), Vector3d(4, 4, 4));
  const ColorLut3d domain =
      camctl::parseCube(smallCube("DOMAIN_MIN 0 0 -1\nDOMAIN_MAX 1 2 1\nLUT_3D_SIZE 2\n"));
  EXPECT_EQ(domain.domainMin(), Vector3d(0, 0, -1));
  EXPECT_EQ(domain.domainMax(), Vector3d(1, 2, 1));
}

TEST(CubeFile, RejectsEveryMalformedFile) {
  const std::string good = smallCube();
  ASSERT_NO_THROW(camctl::parseCube(good));
  // Truncated: one table line short, or cut in the middle of a line.
  expectMalformed(good.substr(0, good.rfind("1 1 1")), "truncated");
  expectMalformed(good.substr(0, good.size() - 3), "exactly 3 numbers");
  expectMalformed("LUT_3D_SIZE 2\n", "truncated");
  // Too many lines for the size.
  expectMalformed(good + "0.5 0.5 0.5\n", "more table lines");
  // Wrong or missing size.
  expectMalformed(smallCube("LUT_3D_SIZE 3\n"), "truncated");
  expectMalformed(smallCube("LUT_3D_SIZE 1\n"), "LUT_3D_SIZE must be");
  expectMalformed(smallCube("LUT_3D_SIZE 257\n"), "LUT_3D_SIZE must be");
  expectMalformed(smallCube("LUT_3D_SIZE 2.5\n"), "LUT_3D_SIZE must be");
  expectMalformed(smallCube("LUT_3D_SIZE two\n"), "not a finite number");
  expectMalformed(smallCube("LUT_3D_SIZE\n"), "needs 1 value");
  expectMalformed(smallCube("LUT_3D_SIZE 2\nLUT_3D_SIZE 2\n"), "given twice");
  expectMalformed(smallCube(""), "before LUT_3D_SIZE");
  expectMalformed("", "no LUT_3D_SIZE");
  expectMalformed("# only a comment\nTITLE \"t\"\n", "no LUT_3D_SIZE");
  expectMalformed(smallCube("LUT_1D_SIZE 2\n"), "1D LUTs");
  // Garbage numbers.
  for (const char* line : {"0.5 abc 0.5", "0.5 0.5", "0.5 0.5 0.5 0.5", "nan 0 0", "0 inf 0",
                           "1e999 0 0", "0.5 0.5 0.5x", "0,5 0 0", "- 0 0"}) {
    std::string text = good;
    text.replace(text.find("1 1 0"), 5, line);
    expectMalformed(text, "test.cube:5:");
  }
  expectMalformed(smallCube("LUT_3D_SIZE 2\nDOMAIN_MIN 0 0\n"), "needs 3 value");
  expectMalformed(smallCube("LUT_3D_SIZE 2\nDOMAIN_MIN 0 0 1\nDOMAIN_MAX 1 1 1\n"),
                  "must lie below");
  expectMalformed(smallCube("LUT_3D_SIZE 2\nDOMAIN_MAX 1 1 1\nDOMAIN_MAX 1 1 1\n"), "given twice");
  expectMalformed(smallCube("LUT_3D_SIZE 2\nFOO 1\n"), "unknown keyword 'FOO'");
  expectMalformed(good + "TITLE \"late\"\n", "after the table");
}

TEST(CubeFile, ReportsUnreadableAndMalformedFilesByPath) {
  const fs::path directory = scratchDirectory("malformed");
  EXPECT_THROW(camctl::readCubeFile(directory / "missing.cube"), camctl::Error);
  const fs::path truncated = directory / "truncated.cube";
  {
    std::ofstream out(truncated);
    out << "LUT_3D_SIZE 2\n0 0 0\n";
  }
  try {
    camctl::readCubeFile(truncated);
    FAIL();
  } catch (const camctl::Error& error) {
    EXPECT_NE(std::string(error.what()).find(truncated.string()), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(camctl::readCubeFile(directory), camctl::Error);  // a directory
  EXPECT_EQ(readText(truncated), "LUT_3D_SIZE 2\n0 0 0\n");
}

// A 256³ table is 200 MB: a short text that declares one fails before allocating it.
TEST(CubeFile, HugeDeclaredSizeFailsBeforeAllocating) {
  for (const std::string& text :
       {std::string("LUT_3D_SIZE 256\n0 0 0\n"), std::string("LUT_3D_SIZE 256\n")}) {
    try {
      camctl::parseCube(text, "huge.cube");
      ADD_FAILURE() << text;
    } catch (const camctl::Error& error) {
      EXPECT_EQ(std::string(error.what()),
                "malformed .cube file huge.cube: truncated: LUT_3D_SIZE 256 needs 16777216 table "
                "lines, more than the " +
                    std::to_string(text.size()) + " bytes of the text hold");
    }
  }
  // The bound is the shortest possible table: exactly that many bytes still parse.
  EXPECT_EQ(camctl::parseCube(smallCube(), "small.cube").size(), 2);
  EXPECT_EQ(
      camctl::parseCube("LUT_3D_SIZE 2\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0")
          .size(),
      2);
}
