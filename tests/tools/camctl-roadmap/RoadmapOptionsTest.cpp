// camctl-roadmap's command line (tools/camctl-roadmap/RoadmapOptions) in-process: every
// option reaches the settings, and every malformed, misplaced or missing argument is one
// camctl::Error naming it, before anything is loaded. (CamctlRoadmapTest runs the real
// binary for the errors that need files.)
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "camctl-roadmap/RoadmapOptions.h"
#include "camctl/Error.h"
#include "osgCamCtl/RoadmapNode.h"

using camctl::roadmap::RoadmapOptions;

namespace {

RoadmapOptions parse(std::vector<std::string> args) {
  std::vector<const char*> argv{"camctl-roadmap"};
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  return RoadmapOptions::parse(static_cast<int>(argv.size()), argv.data());
}

std::string errorOf(std::vector<std::string> args) {
  try {
    parse(std::move(args));
  } catch (const camctl::Error& error) {
    return error.what();
  }
  return "<accepted>";
}

#define EXPECT_REJECTED(expected, ...)                               \
  do {                                                               \
    const std::string message = errorOf(__VA_ARGS__);                \
    EXPECT_NE(message.find(expected), std::string::npos) << message; \
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;     \
  } while (false)

}  // namespace

TEST(RoadmapOptions, VisibilityTableOptionsReachTheSettings) {
  const auto build = [](std::initializer_list<const char*> extra) {
    std::vector<std::string> args{"build", "a.osgt", "-o", "a.camroadmap"};
    args.insert(args.end(), extra.begin(), extra.end());
    return parse(args).settings;
  };
  EXPECT_EQ(build({}).visibilityStorage, camctl::VisibilityStorage::Auto);
  EXPECT_EQ(build({}).clusterCells, 6.0f);
  EXPECT_EQ(build({"--visibility", "per-pair"}).visibilityStorage,
            camctl::VisibilityStorage::PerPair);
  EXPECT_EQ(build({"--visibility=clustered"}).visibilityStorage,
            camctl::VisibilityStorage::Clustered);
  EXPECT_EQ(build({"--visibility", "auto", "--clustered-from", "20000"}).clusteredFrom, 20000u);
  EXPECT_EQ(build({"--cluster", "4.5"}).clusterCells, 4.5f);
}

TEST(RoadmapOptions, BuildOptionsReachTheSettings) {
  const RoadmapOptions o = parse({"build",
                                  "level.osgt",
                                  "-o",
                                  "level.camroadmap",
                                  "--dx",
                                  "0.5",
                                  "--rmin=0.1",
                                  "--rmax",
                                  "3",
                                  "--rays",
                                  "64",
                                  "--early-out",
                                  "0",
                                  "--vis-distance",
                                  "0.25",
                                  "--threads",
                                  "3",
                                  "--seed",
                                  "42",
                                  "--ray-caster",
                                  "bullet",
                                  "--bounds",
                                  "-1,-2,-3,4,5,6",
                                  "--fine-box",
                                  "0,0,0,1,1,1,0.125",
                                  "--fine-box",
                                  "2,2,2,3,3,3"});
  EXPECT_EQ(o.command, RoadmapOptions::Command::Build);
  EXPECT_EQ(o.scene, "level.osgt");
  EXPECT_EQ(o.output, "level.camroadmap");
  const camctl::RoadmapSettings& s = o.settings;
  EXPECT_EQ(s.cellSize, 0.5f);
  EXPECT_EQ(s.minRadius, 0.1f);
  EXPECT_EQ(s.maxRadius, 3.0f);
  EXPECT_EQ(s.visibilityRays, 64u);
  EXPECT_EQ(s.earlyOutRays, 0u);
  EXPECT_EQ(s.visibilityDistance, 0.25f);
  EXPECT_EQ(s.threads, 3u);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.rayCaster, camctl::VisibilityRayCaster::Bullet);
  ASSERT_TRUE(s.bounds.has_value());
  EXPECT_EQ(s.bounds->min, Eigen::Vector3f(-1, -2, -3));
  EXPECT_EQ(s.bounds->max, Eigen::Vector3f(4, 5, 6));
  ASSERT_EQ(s.fineRegions.size(), 2u);
  EXPECT_EQ(s.fineRegions[0].cellSize, 0.125f);
  EXPECT_EQ(s.fineRegions[1].cellSize, 0.25f);  // default Δx / 2
  EXPECT_FALSE(o.sphereBudget.has_value());     // --dx given
  // Defaults: the core's, Δx chosen for 3000 spheres.
  const RoadmapOptions d = parse({"build", "a.osgt", "-o", "a.camroadmap"});
  EXPECT_EQ(d.settings, camctl::RoadmapSettings{});
  EXPECT_EQ(d.sphereBudget, std::optional<std::size_t>(3000));
}

TEST(RoadmapOptions, SphereBudgetAndSeedPoints) {
  const RoadmapOptions o = parse({"build", "a.osgt", "-o", "a.camroadmap", "--spheres", "500",
                                  "--seed-point", "1,2,3", "--seed-point=-4,5.5,6", "--fine-box",
                                  "0,0,0,1,1,1", "--fine-box", "2,2,2,3,3,3,0.1"});
  EXPECT_EQ(o.sphereBudget, std::optional<std::size_t>(500));
  ASSERT_EQ(o.settings.seeds.size(), 2u);
  EXPECT_EQ(o.settings.seeds[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(o.settings.seeds[1], Eigen::Vector3f(-4, 5.5f, 6));
  // The fine box without its own Δx follows the chosen one and is not budgeted.
  EXPECT_EQ(o.halfCellFineBoxes, std::vector<std::size_t>{0});
  ASSERT_EQ(o.budgetSettings().fineRegions.size(), 1u);
  EXPECT_EQ(o.budgetSettings().fineRegions[0].cellSize, 0.1f);
  const camctl::RoadmapSettings at = o.settingsAt(0.4f);
  EXPECT_EQ(at.cellSize, 0.4f);
  ASSERT_EQ(at.fineRegions.size(), 2u);
  EXPECT_EQ(at.fineRegions[0].cellSize, 0.2f);
  EXPECT_EQ(at.fineRegions[1].cellSize, 0.1f);
  EXPECT_EQ(at.seeds, o.settings.seeds);
}

TEST(RoadmapOptions, InfoAndRenderOptions) {
  const RoadmapOptions info = parse({"info", "a.camroadmap"});
  EXPECT_EQ(info.command, RoadmapOptions::Command::Info);
  EXPECT_EQ(info.roadmapFile, "a.camroadmap");
  const RoadmapOptions r =
      parse({"render", "a.camroadmap", "a.osgt", "--focus", "1,2,3", "-o", "a.png", "--size",
             "320x200", "--eye", "0,-9,4", "--center=0,0,1", "--up", "0,0,1", "--show",
             "edges,portals", "--opacity", "0.75", "--wireframe"});
  EXPECT_EQ(r.command, RoadmapOptions::Command::Render);
  EXPECT_EQ(r.roadmapFile, "a.camroadmap");
  EXPECT_EQ(r.scene, "a.osgt");
  EXPECT_EQ(*r.focus, osg::Vec3d(1, 2, 3));
  EXPECT_EQ(r.size.width, 320);
  EXPECT_EQ(r.size.height, 200);
  EXPECT_EQ(*r.eye, osg::Vec3d(0, -9, 4));
  EXPECT_EQ(*r.center, osg::Vec3d(0, 0, 1));
  EXPECT_EQ(r.show, unsigned(osgCamCtl::RoadmapNode::Edges | osgCamCtl::RoadmapNode::Portals));
  EXPECT_EQ(*r.opacity, 0.75f);
  EXPECT_TRUE(r.wireframe);
  EXPECT_EQ(parse({"render", "a", "b", "--focus", "0,0,0", "-o", "x.png", "--show", "none"}).show,
            0u);
  EXPECT_EQ(parse({"render", "a", "b", "--focus", "0,0,0", "-o", "x.png", "--show", "all"}).show,
            unsigned(osgCamCtl::RoadmapNode::All));
  EXPECT_TRUE(parse({"--help"}).help);
  EXPECT_TRUE(parse({"build", "-h"}).help);
}

TEST(RoadmapOptions, BadBuildArguments) {
  const std::vector<std::string> b = {"build", "a.osgt", "-o", "a.camroadmap"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = b;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  EXPECT_REJECTED("option '--dx': bad value '0' (Δx must be > 0)", with({"--dx", "0"}));
  EXPECT_REJECTED("option '--dx': bad value '-1'", with({"--dx", "-1"}));
  EXPECT_REJECTED("option '--dx': bad value 'fast'", with({"--dx", "fast"}));
  EXPECT_REJECTED("option '--dx' needs a value", with({"--dx"}));
  EXPECT_REJECTED("option '--dx' needs a value", with({"--dx", "--rays", "4"}));
  EXPECT_REJECTED("r_min 2 exceeds r_max 1 (--rmax)", with({"--rmin", "2", "--rmax", "1"}));
  EXPECT_REJECTED("r_min 5 exceeds r_max 4 (the default 4·Δx", with({"--dx", "1", "--rmin", "5"}));
  EXPECT_REJECTED("option '--spheres': bad value '0'", with({"--spheres", "0"}));
  EXPECT_REJECTED("option '--spheres'", with({"--spheres", "2.5"}));
  EXPECT_REJECTED("option '--spheres' needs a value", with({"--spheres"}));
  EXPECT_REJECTED("options '--dx' and '--spheres' exclude each other",
                  with({"--spheres", "100", "--dx", "1"}));
  EXPECT_REJECTED("option '--seed-point': bad value '1,2'", with({"--seed-point", "1,2"}));
  EXPECT_REJECTED("option '--seed-point'", with({"--seed-point", "1,nan,2"}));
  EXPECT_REJECTED("option '--seed-point'", with({"--seed-point", "1,2,3,4"}));
  EXPECT_REJECTED("option '--rmin'", with({"--rmin", "-1"}));
  EXPECT_REJECTED("option '--rays'", with({"--rays", "0"}));
  EXPECT_REJECTED("option '--early-out': 8 exceeds the rays per pair",
                  with({"--rays", "4", "--early-out", "8"}));
  EXPECT_REJECTED("option '--vis-distance'", with({"--vis-distance", "1.5"}));
  EXPECT_REJECTED("option '--vis-distance'", with({"--vis-distance", "0"}));
  EXPECT_REJECTED("option '--threads'", with({"--threads", "-2"}));
  EXPECT_REJECTED("option '--seed'", with({"--seed", "1.5"}));
  EXPECT_REJECTED("option '--ray-caster'", with({"--ray-caster", "embree"}));
  EXPECT_REJECTED("option '--visibility'", with({"--visibility", "hierarchical"}));
  EXPECT_REJECTED("option '--cluster'", with({"--cluster", "0"}));
  EXPECT_REJECTED("option '--cluster'", with({"--cluster", "-2"}));
  EXPECT_REJECTED("option '--cluster'", with({"--cluster", "nan"}));
  EXPECT_REJECTED("option '--clustered-from'", with({"--clustered-from", "-1"}));
  EXPECT_REJECTED("option '--clustered-from'", with({"--clustered-from", "1.5"}));
  EXPECT_REJECTED("each minimum must be below its maximum", with({"--fine-box", "4,4,4,1,1,1"}));
  EXPECT_REJECTED("the box's Δx must be > 0", with({"--fine-box", "0,0,0,1,1,1,0"}));
  EXPECT_REJECTED("option '--fine-box'", with({"--fine-box", "0,0,0,1,1"}));
  EXPECT_REJECTED("option '--bounds'", with({"--bounds", "0,0,0,1,1,1,0.5"}));
  EXPECT_REJECTED("option '--focus' is not an option of 'build'", with({"--focus", "1,2,3"}));
  EXPECT_REJECTED("build: missing -o FILE", {"build", "a.osgt"});
  EXPECT_REJECTED("build: missing SCENE", {"build", "-o", "a.camroadmap"});
  EXPECT_REJECTED("build: unexpected argument 'b.osgt'", with({"b.osgt"}));
  EXPECT_REJECTED("unknown option '--what'", with({"--what"}));
}

TEST(RoadmapOptions, BadInfoAndRenderArguments) {
  EXPECT_REJECTED("info: missing FILE", {"info"});
  EXPECT_REJECTED("option '--dx' is not an option of 'info'", {"info", "a", "--dx", "1"});
  EXPECT_REJECTED("info: takes no -o", {"info", "a", "-o", "b"});
  const std::vector<std::string> r = {"render", "a.camroadmap", "a.osgt"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = r;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  EXPECT_REJECTED("render: missing --focus", with({"-o", "x.png"}));
  EXPECT_REJECTED("render: missing -o", with({"--focus", "1,2,3"}));
  EXPECT_REJECTED("option '--focus'", with({"--focus", "1,2", "-o", "x.png"}));
  EXPECT_REJECTED("render: missing FILE and SCENE", {"render", "a", "--focus", "1,2,3"});
  EXPECT_REJECTED("the output must be one image", with({"--focus", "1,2,3", "-o", "x.mp4"}));
  EXPECT_REJECTED("the output must be one image", with({"--focus", "1,2,3", "-o", "x_%03d.png"}));
  EXPECT_REJECTED("option '--size'", with({"--focus", "1,2,3", "-o", "x.png", "--size", "0x5"}));
  EXPECT_REJECTED("option '--show': bad value 'cubes'",
                  with({"--focus", "1,2,3", "-o", "x.png", "--show", "spheres,cubes"}));
  EXPECT_REJECTED("option '--opacity'",
                  with({"--focus", "1,2,3", "-o", "x.png", "--opacity", "2"}));
  EXPECT_REJECTED("option '--wireframe' takes no value",
                  with({"--focus", "1,2,3", "-o", "x.png", "--wireframe=yes"}));
  EXPECT_REJECTED("option '--rays' is not an option of 'render'",
                  with({"--focus", "1,2,3", "-o", "x.png", "--rays", "4"}));
  EXPECT_REJECTED("no command", {});
  EXPECT_REJECTED("unknown command 'frobnicate'", {"frobnicate"});
}
