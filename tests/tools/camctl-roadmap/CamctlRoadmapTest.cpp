// Runs the real camctl-roadmap binary: build (Table 1 summary, the file it writes, the
// progress bar on a terminal), info, render (a headless PNG of the visualization over the
// scene) and every bad input: exit status 2, exactly one line on stderr naming the
// problem, and nothing left in the output folder.
#include <pty.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "../../nodes/planning/RoadmapScenes.h"
#include "ToolProcess.h"
#include "camctl/planning/RoadmapFile.h"
#include "osgCamCtl/RoadmapNode.h"

namespace fs = std::filesystem;
using camctl_test::listing;
using camctl_test::ToolResult;

namespace {

// The value printed after `label` on its "  label  value" line.
std::string figure(const std::string& out, const std::string& label) {
  const std::regex line("\\n  " + label + " +([^\\n]*)");
  std::smatch match;
  if (!std::regex_search(out, match, line)) return "<no line '" + label + "'>";
  return match[1];
}

class CamctlRoadmap : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    char name[] = "/tmp/camctl_roadmap_cli_XXXXXX";
    ASSERT_NE(mkdtemp(name), nullptr);
    _root = name;
    fs::create_directories(scenes());
    ASSERT_TRUE(osgDB::writeNodeFile(*roadmap_test::twoRooms(), rooms()));
    ASSERT_TRUE(osgDB::writeNodeFile(*roadmap_test::oneBox(), (scenes() / "box.osgt").string()));
    ASSERT_TRUE(
        osgDB::writeNodeFile(*roadmap_test::linesOnly(), (scenes() / "lines.osgt").string()));
    const osg::ref_ptr<osg::Group> empty = new osg::Group;
    ASSERT_TRUE(osgDB::writeNodeFile(*empty, (scenes() / "empty.osgt").string()));
    std::ofstream(scenes() / "scene.xyz") << "not a scene format\n";
    // The roadmap the info and render tests read: of the scene as the tool loads it
    // (the .osgt, whose text numbers fix the triangle fingerprint).
    osg::ref_ptr<osg::Node> scene = osgDB::readRefNodeFile(rooms());
    ASSERT_TRUE(scene.valid());
    camctl::RoadmapSettings settings = roadmap_test::coarse();
    settings.cellSize = 0.8f;
    osgCamCtl::RoadmapNode::build(*scene, settings)->saveRoadmap(roadmapFile());
    std::vector<char> bytes;
    {
      std::ifstream in(roadmapFile(), std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    bytes[bytes.size() / 2] ^= 0x21;
    std::ofstream(corruptFile(), std::ios::binary).write(bytes.data(), bytes.size());
  }
  static void TearDownTestSuite() {
    std::error_code error;
    fs::remove_all(_root, error);
  }
  void SetUp() override {
    std::error_code error;
    fs::remove_all(out(), error);
    fs::create_directories(out());
    fs::create_directories(logs());
  }

  static fs::path scenes() { return _root / "scenes"; }
  static fs::path out() { return _root / "out"; }
  static fs::path logs() { return _root / "logs"; }
  static std::string rooms() { return (scenes() / "rooms.osgt").string(); }
  static std::string roadmapFile() { return (scenes() / "rooms.camroadmap").string(); }
  static std::string corruptFile() { return (scenes() / "corrupt.camroadmap").string(); }

  ToolResult run(const std::vector<std::string>& args) {
    return camctl_test::runTool(CAMCTL_ROADMAP, args, logs());
  }
  // A bad input: exit 2, one stderr line "camctl-roadmap: ..." containing `expected`,
  // nothing on stdout, and an empty output folder.
  void expectRejected(const std::vector<std::string>& args, const std::string& expected) {
    std::string command;
    for (const std::string& arg : args) command += " " + arg;
    SCOPED_TRACE("camctl-roadmap" + command);
    const ToolResult result = run(args);
    EXPECT_EQ(result.status, 2);
    const std::vector<std::string> lines = result.errLines();
    ASSERT_EQ(lines.size(), 1u) << result.err;
    EXPECT_EQ(lines[0].rfind("camctl-roadmap: ", 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find(expected), std::string::npos) << lines[0];
    EXPECT_TRUE(result.out.empty()) << result.out;
    EXPECT_TRUE(listing(out()).empty());
  }

  static fs::path _root;
};

fs::path CamctlRoadmap::_root;

}  // namespace

TEST_F(CamctlRoadmap, BuildWritesTheRoadmapAndPrintsTable1) {
  const std::string file = (out() / "rooms.camroadmap").string();
  const ToolResult result = run({"build", rooms(), "-o", file, "--dx", "0.8", "--rays", "8",
                                 "--early-out", "4", "--threads", "2", "--seed", "7"});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(result.err.empty()) << result.err;  // no progress bar: stderr is no terminal
  EXPECT_EQ(listing(out()), std::vector<std::string>{"rooms.camroadmap"});
  const camctl::Roadmap roadmap = camctl::RoadmapFile::read(file);
  EXPECT_EQ(roadmap.info().settings.cellSize, 0.8f);
  EXPECT_EQ(roadmap.info().settings.visibilityRays, 8u);
  EXPECT_EQ(roadmap.info().settings.earlyOutRays, 4u);
  EXPECT_EQ(roadmap.info().settings.seed, 7u);
  EXPECT_EQ(figure(result.out, "Polygons"), std::to_string(roadmap_test::kTwoRoomTriangles));
  EXPECT_EQ(figure(result.out, "Spheres"), std::to_string(roadmap.sphereCount()));
  EXPECT_EQ(figure(result.out, "Roadmap nodes"), std::to_string(roadmap.nodeCount()));
  const Eigen::Vector3i grid = roadmap.info().gridResolution;
  EXPECT_EQ(figure(result.out, "Grid resolution"), std::to_string(grid.x()) + "x" +
                                                       std::to_string(grid.y()) + "x" +
                                                       std::to_string(grid.z()) + " (Δx 0.8)");
  EXPECT_EQ(figure(result.out, "Visibility distance").substr(0, 5), "100% ");
  EXPECT_NE(figure(result.out, "Precomputation \\[s\\]").find("visibility"), std::string::npos);
  EXPECT_NE(figure(result.out, "Memory \\[MB\\]").find('.'), std::string::npos);
}

TEST_F(CamctlRoadmap, BuildTakesRegionsAndFineBoxes) {
  const std::string file = (out() / "fine.camroadmap").string();
  const ToolResult result =
      run({"build", rooms(), "-o", file, "--dx", "1", "--rays=4", "--vis-distance", "0.5",
           "--fine-box", "4,2,0,8,6,3.5,0.5", "--fine-box", "0.5,0.5,0.5,2,2,2",
           "--bounds=-0.2,-0.2,-0.2,12.2,8.2,4", "--ray-caster", "bullet", "--rmax", "1.5"});
  ASSERT_EQ(result.status, 0) << result.err;
  const camctl::RoadmapSettings s = camctl::RoadmapFile::read(file).info().settings;
  ASSERT_EQ(s.fineRegions.size(), 2u);
  EXPECT_EQ(s.fineRegions[0].cellSize, 0.5f);
  EXPECT_EQ(s.fineRegions[0].box.max, Eigen::Vector3f(8, 6, 3.5f));
  EXPECT_EQ(s.fineRegions[1].cellSize, 0.5f);  // default: Δx / 2
  ASSERT_TRUE(s.bounds.has_value());
  EXPECT_EQ(s.bounds->min, Eigen::Vector3f(-0.2f, -0.2f, -0.2f));
  EXPECT_EQ(s.visibilityDistance, 0.5f);
  EXPECT_EQ(s.maxRadius, 1.5f);
  EXPECT_EQ(s.rayCaster, camctl::VisibilityRayCaster::Bullet);
  EXPECT_EQ(s.earlyOutRays, 4u);  // the default 8 capped at --rays
  EXPECT_EQ(figure(result.out, "Visibility distance").substr(0, 4), "50% ");
}

// --visibility clustered: the file holds the clustered table and info reports it.
TEST_F(CamctlRoadmap, BuildWritesTheClusteredTableAndInfoReportsIt) {
  const std::string file = (out() / "clustered.camroadmap").string();
  const ToolResult result = run({"build", rooms(), "-o", file, "--dx", "0.8", "--rays", "8",
                                 "--visibility", "clustered", "--cluster", "2"});
  ASSERT_EQ(result.status, 0) << result.err;
  const camctl::Roadmap roadmap = camctl::RoadmapFile::read(file);
  const camctl::ClusteredVisibilityTable* table = roadmap.visibility().clustered();
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(roadmap.info().settings.visibilityStorage, camctl::VisibilityStorage::Clustered);
  EXPECT_EQ(roadmap.info().settings.clusterCells, 2.0f);
  EXPECT_FLOAT_EQ(table->clusterSize(), 1.6f);
  const ToolResult info = run({"info", file});
  ASSERT_EQ(info.status, 0) << info.err;
  char memory[32];
  std::snprintf(memory, sizeof memory, "%.2f MB",
                static_cast<double>(roadmap.visibility().memoryBytes()) / (1024.0 * 1024.0));
  EXPECT_EQ(
      figure(info.out, "Visibility table"),
      "clustered, " + std::to_string(table->clusterCount()) + " clusters of 1.6 (2·Δx), " + memory);
  // auto below its threshold: per-pair.
  const std::string perPair = (out() / "auto.camroadmap").string();
  ASSERT_EQ(run({"build", rooms(), "-o", perPair, "--dx", "0.8", "--rays", "8", "--visibility",
                 "auto", "--clustered-from", "1000000"})
                .status,
            0);
  EXPECT_NE(camctl::RoadmapFile::read(perPair).visibility().perPair(), nullptr);
  fs::remove(file);
  fs::remove(perPair);
}

TEST_F(CamctlRoadmap, BuildDrawsAProgressBarOnATerminal) {
  // stderr (and stdout) on a pseudo-terminal.
  int master = -1;
  const std::string file = (out() / "tty.camroadmap").string();
  const std::string scene = rooms();
  const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const char* argv[] = {CAMCTL_ROADMAP, "build", scene.c_str(), "-o", file.c_str(),
                          "--dx",         "1",     "--rays",      "4",  nullptr};
    execv(CAMCTL_ROADMAP, const_cast<char* const*>(argv));
    _exit(127);
  }
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(master, buffer, sizeof buffer)) > 0;) text.append(buffer, n);
  int status = 0;
  waitpid(pid, &status, 0);
  close(master);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << text;
  EXPECT_NE(text.find("spheres"), std::string::npos) << text;
  EXPECT_NE(text.find("visibility"), std::string::npos) << text;
  EXPECT_NE(text.find("100%"), std::string::npos) << text;
  EXPECT_NE(text.find("########"), std::string::npos) << text;
  EXPECT_NE(text.find("Roadmap nodes"), std::string::npos) << text;
}

TEST_F(CamctlRoadmap, InfoPrintsTable1AndSettings) {
  const ToolResult result = run({"info", roadmapFile()});
  ASSERT_EQ(result.status, 0) << result.err;
  const camctl::Roadmap roadmap = camctl::RoadmapFile::read(roadmapFile());
  EXPECT_EQ(figure(result.out, "Polygons"), std::to_string(roadmap_test::kTwoRoomTriangles));
  EXPECT_EQ(figure(result.out, "Spheres"), std::to_string(roadmap.sphereCount()));
  EXPECT_EQ(figure(result.out, "Roadmap nodes"), std::to_string(roadmap.nodeCount()));
  EXPECT_EQ(figure(result.out, "Roadmap edges"), std::to_string(roadmap.edgeCount()));
  EXPECT_EQ(figure(result.out, "Visibility distance").substr(0, 5), "100% ");
  char memory[32];
  std::snprintf(memory, sizeof memory, "%.2f",
                static_cast<double>(roadmap.memoryBytes()) / (1024.0 * 1024.0));
  EXPECT_EQ(figure(result.out, "Memory \\[MB\\]"), memory);
  EXPECT_EQ(figure(result.out, "Δx"), "0.8");
  EXPECT_EQ(figure(result.out, "r_min / r_max"), "0 / 3.2 (4·Δx)");
  EXPECT_EQ(figure(result.out, "Rays per pair"), "16 (early-out after 8)");
  EXPECT_EQ(figure(result.out, "Seed"), "1");
  EXPECT_EQ(figure(result.out, "Region"), "scene bounding box");
  EXPECT_EQ(figure(result.out, "Visibility pairs")
                .substr(0, std::to_string(roadmap.info().visibilityPairs).size()),
            std::to_string(roadmap.info().visibilityPairs));
  EXPECT_NE(result.out.find("format version 3"), std::string::npos) << result.out;
  EXPECT_EQ(figure(result.out, "Visibility table").rfind("per-pair, ", 0), 0u) << result.out;
  EXPECT_EQ(figure(result.out, "Seed points"), "none (all free space kept)");
  EXPECT_EQ(figure(result.out, "Visibility occluders"), "the collision scene");
  EXPECT_EQ(result.out.find("Dropped by seed points"), std::string::npos) << result.out;
  // A version 1 file (before seed points) still reads.
  const ToolResult old = run({"info", std::string(CAMCTL_SOURCE_DIR) +
                                          "/tests/core/planning/data/room-format-v1.camroadmap"});
  ASSERT_EQ(old.status, 0) << old.err;
  EXPECT_NE(old.out.find("format version 1"), std::string::npos) << old.out;
  EXPECT_EQ(figure(old.out, "Seed points"), "none (all free space kept)");
}

// Issue #18: without --dx, Δx is picked for --spheres; --seed-point keeps only the free space
// connected to it (the closed box's inside, not the void of the larger --bounds round it),
// and info reports what was dropped.
TEST_F(CamctlRoadmap, BuildForASphereBudgetKeepsTheSeededSpace) {
  const std::string file = (out() / "box.camroadmap").string();
  const std::string box = (scenes() / "box.osgt").string();
  const ToolResult result =
      run({"build", box, "-o", file, "--spheres", "150", "--rays", "4", "--bounds",
           "-2,-2,-2,8,8,5", "--seed-point", "3,3,1.5", "--seed-point=40,40,40"});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(result.err.empty()) << result.err;
  EXPECT_NE(result.out.find("chosen for --spheres 150"), std::string::npos) << result.out;
  const camctl::Roadmap roadmap = camctl::RoadmapFile::read(file);
  const camctl::RoadmapBuildInfo& info = roadmap.info();
  EXPECT_EQ(info.settings.seeds.size(), 2u);
  EXPECT_EQ(info.unreachedSeeds, std::vector<std::uint32_t>{1});
  EXPECT_GT(info.droppedSpheres, 0u);
  // The budget counts the kept spheres.
  EXPECT_GT(roadmap.sphereCount(), 150u * 7 / 10);
  EXPECT_LT(roadmap.sphereCount(), 150u * 13 / 10);
  for (const camctl::Sphere& s : roadmap.spheres()) {
    EXPECT_TRUE((s.center.array() - s.radius >= 0.0f).all()) << s.center.transpose();
    EXPECT_TRUE((s.center.array() + s.radius <= Eigen::Array3f(6, 6, 3)).all());
  }
  const ToolResult info2 = run({"info", file});
  ASSERT_EQ(info2.status, 0) << info2.err;
  EXPECT_EQ(figure(info2.out, "Seed points"), "3,3,1.5; 40,40,40");
  EXPECT_EQ(figure(info2.out, "Dropped by seed points")
                .rfind(std::to_string(info.droppedSpheres) + " spheres (", 0),
            0u)
      << info2.out;
  EXPECT_EQ(figure(info2.out, "Unreached seed points"), "40,40,40");
  // --dx still sets Δx (no budget search).
  const ToolResult fixed = run({"build", box, "-o", file, "--dx", "0.75", "--rays", "4"});
  ASSERT_EQ(fixed.status, 0) << fixed.err;
  EXPECT_EQ(fixed.out.find("chosen for"), std::string::npos);
  EXPECT_EQ(camctl::RoadmapFile::read(file).info().settings.cellSize, 0.75f);
}

TEST_F(CamctlRoadmap, RenderDrawsTheVisualizationOverTheScene) {
  const std::string png = (out() / "rooms.png").string();
  const std::vector<std::string> view = {"--size",  "160x120",  "--eye",
                                         "6,-7,22", "--center", "6,4,0"};
  std::vector<std::string> args = {"render", roadmapFile(), rooms(),     "--focus", "3,4,2",
                                   "-o",     png,           "--opacity", "1"};
  args.insert(args.end(), view.begin(), view.end());
  ToolResult result = run(args);
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(result.err.empty()) << result.err;
  EXPECT_NE(result.out.find("focus sphere"), std::string::npos) << result.out;
  EXPECT_EQ(listing(out()), std::vector<std::string>{"rooms.png"});
  const cv::Mat image = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_EQ(image.cols, 160);
  ASSERT_EQ(image.rows, 120);
  int red = 0, green = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);  // BGR
      red += p[2] > p[1] + 40 && p[2] > p[0] + 40;
      green += p[1] > p[2] + 40 && p[1] > p[0] + 40;
    }
  EXPECT_GT(green, 300);  // the focus room
  EXPECT_GT(red, 100);    // hidden parts of the other room

  // The same view with --show none is the scene alone: no visibility colors.
  const std::string plain = (out() / "plain.png").string();
  args = {"render", roadmapFile(), rooms(), "--focus", "3,4,2", "-o", plain, "--show", "none"};
  args.insert(args.end(), view.begin(), view.end());
  result = run(args);
  ASSERT_EQ(result.status, 0) << result.err;
  const cv::Mat scene = cv::imread(plain, cv::IMREAD_COLOR);
  int colored = 0;
  for (int y = 0; y < scene.rows; ++y)
    for (int x = 0; x < scene.cols; ++x) {
      const cv::Vec3b p = scene.at<cv::Vec3b>(y, x);
      colored += std::abs(p[2] - p[1]) > 40;
    }
  EXPECT_EQ(colored, 0);

  // Wireframe, all parts, default opacity: renders too.
  args = {"render", roadmapFile(), rooms(), "--focus",     "9,2.5,2", "-o",
          plain,    "--show",      "all",   "--wireframe", "--size",  "96x64"};
  EXPECT_EQ(run(args).status, 0);
}

TEST_F(CamctlRoadmap, BadBuildInputs) {
  // (Malformed options are covered in-process by RoadmapOptionsTest.)
  const std::string file = (out() / "x.camroadmap").string();
  expectRejected({"build", (scenes() / "missing.osgt").string(), "-o", file}, "missing.osgt");
  expectRejected({"build", (scenes() / "scene.xyz").string(), "-o", file}, "no osgDB plugin");
  expectRejected({"build", (scenes() / "lines.osgt").string(), "-o", file}, "no triangles");
  expectRejected({"build", (scenes() / "empty.osgt").string(), "-o", file}, "nothing to draw");
  expectRejected({"build", rooms(), "-o", file, "--dx", "0"}, "'--dx'");
  expectRejected({"build", rooms(), "-o", file, "--spheres", "0"}, "option '--spheres'");
  expectRejected({"build", rooms(), "-o", file, "--spheres", "many"}, "option '--spheres'");
  expectRejected({"build", rooms(), "-o", file, "--spheres", "10", "--dx", "1"},
                 "options '--dx' and '--spheres' exclude each other");
  expectRejected({"build", rooms(), "-o", file, "--seed-point", "1,2"}, "option '--seed-point'");
  expectRejected({"build", rooms(), "-o", file, "--seed-point", "nan,0,0"},
                 "option '--seed-point'");
  expectRejected({"build", rooms(), "-o", file, "--seed-point", "100,100,100", "--dx", "1"},
                 "no seed point reaches the free space");
  expectRejected({"build", rooms(), "-o", file, "--rmin", "2", "--rmax", "1"},
                 "r_min 2 exceeds r_max 1");
  // A Δx too fine for the memory budget: refused by its estimate before anything is
  // allocated (camctl/planning/RoadmapEstimate.h).
  expectRejected({"build", rooms(), "-o", file, "--dx", "0.0001"},
                 "raise the limit with --max-memory");
  expectRejected({"build", rooms(), "-o", file, "--dx", "0.5", "--max-memory", "64K"},
                 "the roadmap at Δx 0.5");
  expectRejected({"build", rooms(), "-o", file, "--max-memory", "lots"}, "'--max-memory'");
  expectRejected({"build", rooms(), "-o", (out() / "no" / "x.camroadmap").string()},
                 "does not exist");
  expectRejected({"build", rooms(), "-o", out().string()}, "is a directory");
  // The output is the scene itself (also through a link): refused before anything is built.
  expectRejected({"build", rooms(), "-o", rooms()}, "is the input");
  if (geteuid() != 0) {  // root writes anywhere
    const fs::path locked = out() / "locked";
    fs::create_directories(locked);
    chmod(locked.c_str(), 0555);
    const ToolResult result = run({"build", rooms(), "-o", (locked / "x.camroadmap").string()});
    EXPECT_EQ(result.status, 2);
    EXPECT_EQ(result.errLines().size(), 1u) << result.err;
    EXPECT_TRUE(listing(locked).empty());
    chmod(locked.c_str(), 0755);
    fs::remove(locked);
  }
}

TEST_F(CamctlRoadmap, BadInfoAndRenderInputs) {
  const std::string png = (out() / "x.png").string();
  expectRejected({"info", (scenes() / "missing.camroadmap").string()}, "missing.camroadmap");
  expectRejected({"info", corruptFile()}, "corrupt.camroadmap");
  // The roadmap belongs to another scene.
  expectRejected(
      {"render", roadmapFile(), (scenes() / "box.osgt").string(), "--focus", "1,1,1", "-o", png},
      "rooms.camroadmap");
  expectRejected({"render", roadmapFile(), rooms(), "--focus", "300,4,2", "-o", png},
                 "outside the scene");
  expectRejected({"render", roadmapFile(), rooms(), "--focus", "3,4,2", "-o",
                  (out() / "no" / "x.png").string()},
                 "does not exist");
  expectRejected({"frobnicate"}, "unknown command 'frobnicate'");
}
