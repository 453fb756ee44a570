#include "camctl-view/ViewOptions.h"

#include <gtest/gtest.h>

#include <vector>

#include "camctl/Error.h"
#include "common/ViewArguments.h"

using camctl::view::ViewOptions;

namespace {

ViewOptions parse(std::vector<const char*> args) {
  args.insert(args.begin(), "camctl-view");
  return ViewOptions::parse(static_cast<int>(args.size()), args.data());
}

}  // namespace

TEST(ViewOptions, Defaults) {
  const ViewOptions options = parse({"a.osgt"});
  EXPECT_EQ(options.models, std::vector<std::string>{"a.osgt"});
  EXPECT_EQ(options.size.width, 1280);
  EXPECT_EQ(options.size.height, 720);
  EXPECT_EQ(options.frames, 1);
  EXPECT_EQ(options.output, "out.png");
  EXPECT_FALSE(options.eye || options.center || options.up || options.orbit || options.stats);
  EXPECT_TRUE(options.pathFile.empty());
}

TEST(ViewOptions, ParsesEveryOption) {
  const ViewOptions options =
      parse({"a.osgt", "--size", "64x48", "b.obj", "--frames=9", "--eye", "-1,2.5,-3e1",
             "--center=0,0,0", "--up", "0,0,1", "--out", "x_%03d.png", "--stats", "--", "--c.ac"});
  EXPECT_EQ(options.models, (std::vector<std::string>{"a.osgt", "b.obj", "--c.ac"}));
  EXPECT_EQ(options.size.width, 64);
  EXPECT_EQ(options.size.height, 48);
  EXPECT_EQ(options.frames, 9);
  EXPECT_EQ(*options.eye, osg::Vec3d(-1, 2.5, -30));
  EXPECT_EQ(*options.center, osg::Vec3d(0, 0, 0));
  EXPECT_EQ(*options.up, osg::Vec3d(0, 0, 1));
  EXPECT_EQ(options.output, "x_%03d.png");
  EXPECT_TRUE(options.stats);
  EXPECT_TRUE(parse({"a.osgt", "--orbit"}).orbit);
  EXPECT_EQ(parse({"a.osgt", "--path", "p.path"}).pathFile, "p.path");
  EXPECT_TRUE(parse({"--help"}).help);  // no model needed
}

TEST(ViewOptions, RejectsMisuse) {
  EXPECT_THROW(parse({}), camctl::Error);                                    // no model
  EXPECT_THROW(parse({"a.osgt", "--bogus"}), camctl::Error);                 // unknown option
  EXPECT_THROW(parse({"a.osgt", "--size"}), camctl::Error);                  // missing value
  EXPECT_THROW(parse({"a.osgt", "--size", "--stats"}), camctl::Error);       // forgotten value
  EXPECT_THROW(parse({"a.osgt", "--stats=1"}), camctl::Error);               // flag with value
  EXPECT_THROW(parse({"a.osgt", "--orbit", "--path", "p"}), camctl::Error);  // two cameras
  EXPECT_THROW(parse({"a.osgt", "--up", "0,0,1", "--orbit"}), camctl::Error);
  EXPECT_THROW(parse({"a.osgt", "--out", ""}), camctl::Error);
  EXPECT_EQ(parse({"a.osgt", "--eye", "-5,0,0"}).eye->x(), -5.0);  // one dash is a value
}

TEST(ViewOptions, StrictNumbers) {
  EXPECT_THROW(camctl::cli::parseSize("--size", " 64x48"), camctl::Error);
  EXPECT_THROW(camctl::cli::parseSize("--size", "+64x48"), camctl::Error);
  EXPECT_THROW(camctl::cli::parseSize("--size", "64X48"), camctl::Error);
  EXPECT_THROW(camctl::cli::parseSize("--size", "8193x2"), camctl::Error);
  EXPECT_EQ(camctl::cli::parseSize("--size", "8192x1").width, 8192);
  EXPECT_THROW(camctl::cli::parseFrames("--frames", "3 "), camctl::Error);
  EXPECT_THROW(camctl::cli::parseFrames("--frames", "0x10"), camctl::Error);
  EXPECT_THROW(camctl::cli::parseVector("--eye", "1,2,inf"), camctl::Error);
  EXPECT_THROW(camctl::cli::parseVector("--eye", "1,2,3,"), camctl::Error);
  for (const char* size : {"0x0", "abc", "-64x48", "64x0", "64x", "x48", "64x48x2", "100000x100000",
                           "99999999999999999999x2", ""})
    EXPECT_THROW(camctl::cli::parseSize("--size", size), camctl::Error) << size;
  for (const char* frames : {"0", "-3", "abc", "1.5", "2000000", ""})
    EXPECT_THROW(camctl::cli::parseFrames("--frames", frames), camctl::Error) << frames;
  for (const char* vector : {"1,2", "1,2,3,4", "a,b,c", "1,,2", "nan,0,0", "1;2;3", ""})
    EXPECT_THROW(camctl::cli::parseVector("--eye", vector), camctl::Error) << vector;
  try {
    camctl::cli::parseSize("--size", "abc");
    FAIL();
  } catch (const camctl::Error& e) {
    EXPECT_STREQ(e.what(),
                 "option '--size': bad value 'abc' (expected WIDTHxHEIGHT, e.g. 1280x720)");
  }
}

namespace {

using camctl::view::StereoOptions;

std::string errorOf(std::vector<const char*> args) {
  try {
    parse(std::move(args));
  } catch (const camctl::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ViewOptions, StereoDefaultsToThePcPreset) {
  EXPECT_FALSE(parse({"a.osgt"}).stereo);
  const ViewOptions options = parse({"a.osgt", "--stereo", "anaglyph"});
  ASSERT_TRUE(options.stereo);
  EXPECT_EQ(options.stereo->layout, StereoOptions::Layout::Anaglyph);
  EXPECT_EQ(options.stereo->display.name, "PC");
  EXPECT_EQ(options.stereo->targetRange, (camctl::DepthRange{-8.0, 14.0}));  // Table 2
  EXPECT_EQ(options.stereo->velocity, 10.0);
  EXPECT_FALSE(options.stereo->fixed);
}

TEST(ViewOptions, ParsesEveryStereoOption) {
  const ViewOptions tv = parse({"a.osgt", "--display", "tv", "--stereo=sbs", "--fixed-stereo"});
  ASSERT_TRUE(tv.stereo);
  EXPECT_EQ(tv.stereo->layout, StereoOptions::Layout::SideBySide);
  EXPECT_EQ(tv.stereo->display.viewerDistance, 300.0);
  EXPECT_EQ(tv.stereo->targetRange, (camctl::DepthRange{-51.4, 86.5}));
  EXPECT_TRUE(tv.stereo->fixed);
  EXPECT_EQ(parse({"a.osgt", "--stereo", "tb", "--display", "3ds"}).stereo->targetRange,
            (camctl::DepthRange{-1.0, 1.5}));
  const ViewOptions custom = parse({"a.osgt", "--stereo", "separate", "--display", "10,65,6",
                                    "--target-range", "-20,30", "--velocity", "25"});
  EXPECT_EQ(custom.stereo->layout, StereoOptions::Layout::Separate);
  EXPECT_EQ(custom.stereo->display.screenWidth, 10.0);
  EXPECT_EQ(custom.stereo->display.viewerDistance, 65.0);
  EXPECT_EQ(custom.stereo->display.eyeSeparation, 6.0);
  EXPECT_EQ(custom.stereo->targetRange, (camctl::DepthRange{-20.0, 30.0}));
  EXPECT_EQ(custom.stereo->velocity, 25.0);
  // Two lengths: the average eye separation.
  EXPECT_EQ(parse({"a.osgt", "--stereo", "tb", "--display", "50,70", "--target-range", "-1,2"})
                .stereo->display.eyeSeparation,
            6.5);
}

TEST(ViewOptions, RejectsBadStereoValuesNamingTheOption) {
  struct Case {
    std::vector<const char*> args;
    const char* says;
  };
  const std::vector<Case> cases = {
      {{"--stereo", "interlaced"}, "option '--stereo': bad value 'interlaced' (expected one of"},
      {{"--stereo", "anaglyph", "--display", "0,65,6.5"}, "screen width w_s must be > 0"},
      {{"--stereo", "anaglyph", "--display", "-50,65,6.5"}, "screen width w_s must be > 0"},
      {{"--stereo", "anaglyph", "--display", "50,0,6.5"}, "viewer distance d_v must be > 0"},
      {{"--stereo", "anaglyph", "--display", "50,65,0"}, "eye separation d_e must be > 0"},
      {{"--stereo", "anaglyph", "--display", "50,65,-6.5"}, "eye separation d_e must be > 0"},
      {{"--stereo", "anaglyph", "--display", "nan,65,6.5"}, "option '--display': bad value"},
      {{"--stereo", "anaglyph", "--display", "50,65,6.5,1"}, "w_s,d_v,d_e"},
      {{"--stereo", "anaglyph", "--display", "hdtv"}, "expected tv, pc, 3ds"},
      {{"--stereo", "anaglyph", "--target-range", "5,1"}, "needs near < far"},
      {{"--stereo", "anaglyph", "--target-range", "2,2"}, "needs near < far"},
      {{"--stereo", "anaglyph", "--target-range", "nan,14"}, "finite"},
      {{"--stereo", "anaglyph", "--target-range", "-8,nan"}, "finite"},
      {{"--stereo", "anaglyph", "--target-range", "-8,inf"}, "divergence limit"},
      {{"--stereo", "anaglyph", "--target-range", "-8"}, "expected 2"},
      {{"--stereo", "anaglyph", "--target-range", "-65,14"}, "z1 > -d_v = -65"},
      {{"--stereo", "anaglyph", "--display", "50,65,6.5"}, "'--target-range' is needed"},
      {{"--stereo", "anaglyph", "--velocity", "0"}, "option '--velocity': bad value '0'"},
      {{"--stereo", "anaglyph", "--velocity", "nan"}, "option '--velocity': bad value 'nan'"},
      {{"--display", "tv"}, "option '--display' needs '--stereo"},
      {{"--fixed-stereo"}, "option '--fixed-stereo' needs '--stereo"},
      {{"--target-range", "-1,1"}, "option '--target-range' needs '--stereo"},
      {{"--stereo", "anaglyph", "--fixed-stereo=yes"}, "takes no value"},
      {{"--stereo"}, "option '--stereo' needs a value"},
  };
  for (const Case& k : cases) {
    std::vector<const char*> args = k.args;
    args.insert(args.begin(), "a.osgt");
    const std::string message = errorOf(args);
    EXPECT_NE(message.find(k.says), std::string::npos)
        << ::testing::PrintToString(k.args) << " -> '" << message << "'";
  }
}

TEST(ViewOptions, SeparateEyesGetTheirOwnFileNames) {
  EXPECT_EQ(StereoOptions::eyeOutput("out.png", true), "out-left.png");
  EXPECT_EQ(StereoOptions::eyeOutput("dir/f_%04d.png", false), "dir/f_%04d-right.png");
  EXPECT_EQ(StereoOptions::eyeOutput("/tmp/clip.mp4", true), "/tmp/clip-left.mp4");
}
