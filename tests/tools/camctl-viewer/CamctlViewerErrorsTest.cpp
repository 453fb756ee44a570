// camctl-viewer's bad input: each case exits with status 2 and one line on stderr that
// starts "camctl-viewer: ", names the input and says what is wrong; it never crashes.
#include <gtest/gtest.h>
#include <osg/Geode>
#include <osg/ShapeDrawable>
#include <osgDB/WriteFile>

#include <fstream>

#include "ViewerRun.h"

namespace {

using camctl_test::ToolResult;
using camctl_test::ViewerRun;

class CamctlViewerErrors : public ::testing::Test {
 protected:
  ToolResult runViewer(const std::vector<std::string>& args,
                       const camctl_test::Environment& env = {}) {
    return camctl_test::runTool(CAMCTL_VIEWER, args, _run.logs(), env);
  }
  std::string file(const std::string& name, const std::string& text) {
    const std::string path = _run.path(name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::string events(const std::string& text) { return file("events.txt", text); }
  // Headless, so that only the bad input can fail.
  static std::vector<std::string> headless(std::vector<std::string> args) {
    args.insert(args.begin(), {"--headless", "--window", "0", "0", "32", "24"});
    return args;
  }

  // Exit 2, exactly one line on stderr, ours, naming `input` and saying `what`.
  void expectError(const ToolResult& result, const std::string& input, const std::string& what) {
    SCOPED_TRACE("stderr: " + result.err);
    EXPECT_EQ(result.status, 2);
    const std::vector<std::string> lines = result.errLines();
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(lines[0].rfind("camctl-viewer: ", 0), 0u);
    EXPECT_NE(lines[0].find(input), std::string::npos) << "does not name " << input;
    EXPECT_NE(lines[0].find(what), std::string::npos) << "does not say " << what;
  }

  ViewerRun _run;
};

TEST_F(CamctlViewerErrors, HelpPrintsTheOptionsAndExitsZero) {
  const ToolResult result = runViewer({"--help"});
  EXPECT_EQ(result.status, 0);
  for (const char* option : {"--window", "--screen", "--roadmap", "--headless", "--events", "F2"})
    EXPECT_NE(result.out.find(option), std::string::npos) << option;
}

TEST_F(CamctlViewerErrors, NoModel) {
  expectError(runViewer(headless({})), "no model given", "see --help");
}

TEST_F(CamctlViewerErrors, MissingModel) {
  expectError(runViewer(headless({_run.path("nowhere.osgt").string()})), "nowhere.osgt",
              "file not found");
}

TEST_F(CamctlViewerErrors, UnreadableModel) {
  expectError(runViewer(headless({file("broken.osgt", "not a scene\n")})), "broken.osgt",
              "cannot read model");
}

TEST_F(CamctlViewerErrors, UnknownOption) {
  expectError(runViewer({"--wobble", camctl_test::townModel()}), "'--wobble'", "unknown option");
}

TEST_F(CamctlViewerErrors, BadWindow) {
  expectError(runViewer(headless({camctl_test::townModel(), "--window", "0", "0", "wide", "1"})),
              "--window", "wide");
}

TEST_F(CamctlViewerErrors, NoDisplayWithoutHeadless) {
  expectError(runViewer({camctl_test::townModel()}, {{"DISPLAY", ""}}), "no DISPLAY", "--headless");
}

TEST_F(CamctlViewerErrors, DisplayWithoutAServer) {
  expectError(runViewer({camctl_test::townModel(), "--roadmap", camctl_test::townRoadmap()},
                        {{"DISPLAY", ":989"}}),
              "':989'", "cannot open a window");
}

TEST_F(CamctlViewerErrors, MissingRoadmap) {
  expectError(runViewer(headless(
                  {camctl_test::townModel(), "--roadmap", _run.path("none.camroadmap").string()})),
              "none.camroadmap", "");
}

TEST_F(CamctlViewerErrors, RoadmapOfAnotherScene) {
  osg::ref_ptr<osg::Geode> box = new osg::Geode;
  box->addDrawable(new osg::ShapeDrawable(new osg::Box(osg::Vec3(), 10.0f)));
  const std::string model = _run.path("box.osgt").string();
  ASSERT_TRUE(osgDB::writeNodeFile(*box, model));
  expectError(runViewer(headless({model, "--roadmap", camctl_test::townRoadmap()})),
              "town.camroadmap", "built for a different scene");
}

TEST_F(CamctlViewerErrors, MissingEventsFile) {
  expectError(
      runViewer(headless({camctl_test::townModel(), "--events", _run.path("none.txt").string()})),
      "none.txt", "cannot read events file");
}

TEST_F(CamctlViewerErrors, BadEventsFileLine) {
  expectError(runViewer(headless(
                  {camctl_test::townModel(), "--events", events("0.1 key h\n\n0.5 wiggle 3 4\n")})),
              "events.txt:3:", "unknown event 'wiggle'");
}

TEST_F(CamctlViewerErrors, BothBalances) {
  expectError(runViewer(headless(
                  {camctl_test::townModel(), "--balance", "a.cube", "--balance-colors", "b.csv"})),
              "--balance-colors", "exclude each other");
}

TEST_F(CamctlViewerErrors, BadCubeFile) {
  expectError(runViewer(headless({camctl_test::townModel(), "--roadmap", camctl_test::townRoadmap(),
                                  "--balance", file("look.cube", "LUT_3D_SIZE 2\n0 0 0\n")})),
              "look.cube", "");
}

TEST_F(CamctlViewerErrors, RoadmapTooLargeForTheMemoryBudget) {
  // The roadmap built at start-up is estimated first: a Δx far too fine is refused at once,
  // and the viewer goes on without the kit's cameras, saying why in one line.
  const ToolResult run = runViewer(headless({camctl_test::townModel(), "--dx", "0.001"}));
  EXPECT_EQ(run.status, 0) << run.err;
  ASSERT_EQ(run.errLines().size(), 1u) << run.err;
  EXPECT_EQ(run.errLines()[0].rfind("camctl-viewer: warning: no roadmap", 0), 0u) << run.err;
  EXPECT_NE(run.err.find("the roadmap at Δx 0.001"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("--max-memory"), std::string::npos) << run.err;
  expectError(runViewer(headless({camctl_test::townModel(), "--max-memory", "-3"})),
              "'--max-memory'", "bad value '-3'");
}

}  // namespace
