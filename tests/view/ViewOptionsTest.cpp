#include "ViewOptions.h"

#include <gtest/gtest.h>

#include <vector>

#include "camctl/Error.h"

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
  EXPECT_THROW(ViewOptions::parseSize("--size", " 64x48"), camctl::Error);
  EXPECT_THROW(ViewOptions::parseSize("--size", "+64x48"), camctl::Error);
  EXPECT_THROW(ViewOptions::parseSize("--size", "64X48"), camctl::Error);
  EXPECT_THROW(ViewOptions::parseSize("--size", "8193x2"), camctl::Error);
  EXPECT_EQ(ViewOptions::parseSize("--size", "8192x1").width, 8192);
  EXPECT_THROW(ViewOptions::parseFrames("--frames", "3 "), camctl::Error);
  EXPECT_THROW(ViewOptions::parseFrames("--frames", "0x10"), camctl::Error);
  EXPECT_THROW(ViewOptions::parseVector("--eye", "1,2,inf"), camctl::Error);
  EXPECT_THROW(ViewOptions::parseVector("--eye", "1,2,3,"), camctl::Error);
  for (const char* size : {"0x0", "abc", "-64x48", "64x0", "64x", "x48", "64x48x2", "100000x100000",
                           "99999999999999999999x2", ""})
    EXPECT_THROW(ViewOptions::parseSize("--size", size), camctl::Error) << size;
  for (const char* frames : {"0", "-3", "abc", "1.5", "2000000", ""})
    EXPECT_THROW(ViewOptions::parseFrames("--frames", frames), camctl::Error) << frames;
  for (const char* vector : {"1,2", "1,2,3,4", "a,b,c", "1,,2", "nan,0,0", "1;2;3", ""})
    EXPECT_THROW(ViewOptions::parseVector("--eye", vector), camctl::Error) << vector;
  try {
    ViewOptions::parseSize("--size", "abc");
    FAIL();
  } catch (const camctl::Error& e) {
    EXPECT_STREQ(e.what(),
                 "option '--size': bad value 'abc' (expected WIDTHxHEIGHT, e.g. 1280x720)");
  }
}
