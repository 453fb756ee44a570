// ProgressBar off a terminal (a log file here): a plain line at most every interval, the
// first only after a whole interval, so quick runs print nothing.
#include "common/ProgressBar.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

using camctl::common::ProgressBar;
using namespace std::chrono_literals;

namespace {

constexpr auto kInterval = 200ms;

std::string contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  char buffer[256];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, file)) text.append(buffer, n);
  return text;
}

std::size_t lines(const std::string& text) {
  std::size_t n = 0;
  for (const char c : text) n += c == '\n';
  return n;
}

}  // namespace

TEST(ProgressBar, OffATerminalPrintsAPlainLineEveryInterval) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  {
    ProgressBar bar(true, log, kInterval);
    EXPECT_TRUE(bar.enabled());
    EXPECT_FALSE(bar.terminal());
    bar.update("spheres", 0.1f);
    EXPECT_EQ(contents(log), "");  // shorter than the interval: nothing
    std::this_thread::sleep_for(kInterval + 50ms);
    bar.update("spheres", 0.5f);
    bar.update("spheres", 0.6f);  // within the interval of the last line
    std::string text = contents(log);
    EXPECT_EQ(lines(text), 1u) << text;
    EXPECT_EQ(text.rfind("spheres  50% (elapsed 0:0", 0), 0u) << text;
    std::this_thread::sleep_for(kInterval + 50ms);
    bar.update("visibility", 0.25f);
    text = contents(log);
    ASSERT_EQ(lines(text), 2u) << text;
    EXPECT_NE(text.find("\nvisibility  25% (elapsed 0:0"), std::string::npos) << text;
    // The stage has just begun: no rate, no ETA yet.
    EXPECT_NE(text.find(", ETA ?)\n"), std::string::npos) << text;
    EXPECT_EQ(text.find('\r'), std::string::npos);  // no terminal redraws
    EXPECT_EQ(text.find('['), std::string::npos);
  }
  std::fclose(log);
}

TEST(ProgressBar, CountsFramesOffATerminalAndStaysSilentWhenNotWanted) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  {
    ProgressBar frames(true, log, kInterval);
    frames.count(1, 10);
    std::this_thread::sleep_for(kInterval + 50ms);
    frames.count(3, 10);
    frames.count(0, 0);
    const std::string text = contents(log);
    EXPECT_EQ(text.rfind("3/10 frames  30% (elapsed 0:0", 0), 0u) << text;
    EXPECT_NE(text.find(", ETA 0:0"), std::string::npos) << text;
    EXPECT_EQ(lines(text), 1u);
    ProgressBar quiet(false, log, 0ms);
    EXPECT_FALSE(quiet.enabled());
    quiet.update("spheres", 0.5f);
    quiet.count(5, 10);
    EXPECT_EQ(contents(log), text);
  }
  std::fclose(log);
}
