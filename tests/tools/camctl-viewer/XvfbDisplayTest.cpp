// The X server fixture of the windowed tests and bench_viewer (tests/support/XvfbDisplay.h).
#include "XvfbDisplay.h"

#include "XTestInput.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

namespace {

using camctl_test::XvfbDisplay;

TEST(XvfbDisplay, StartsOnAFreeNumberAcceptsClientsAndStops) {
  std::string name;
  {
    XvfbDisplay first, second;
    name = first.name();
    EXPECT_NE(first.name(), second.name());
    const camctl_test::XTestInput client(first.name());  // throws if it cannot connect
    EXPECT_EQ(client.screenSize(), cv::Size(640, 480));
  }
  EXPECT_FALSE(std::filesystem::exists("/tmp/.X11-unix/X" + name.substr(1)))
      << "the server outlived its fixture";
}

TEST(XvfbDisplay, MissingXvfbIsAnErrorThatSaysSo) {
  try {
    XvfbDisplay display(640, 480, "/nonexistent/Xvfb");
    FAIL() << "started " << display.name();
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("'/nonexistent/Xvfb' not found"), std::string::npos)
        << error.what();
  }
}

TEST(XvfbDisplay, XvfbThatExitsIsAnError) {
  // `false` exits at once with status 1 on every display number.
  EXPECT_THROW(XvfbDisplay(640, 480, "false"), std::runtime_error);
}

}  // namespace
