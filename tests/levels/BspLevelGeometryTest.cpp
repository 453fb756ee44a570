// BspLevelGeometry on real OpenArena levels (Debian's openarena-data / openarena-081-maps):
// the brush collision agrees with OSG's render triangles on solid walls, and where the two
// differ, the contents say they should (a non-solid or undrawn face in OSG's triangles, a clip
// brush or an undrawn brush side in ours); water, fog, trigger and clip brushes are in or out
// as their flags say; the occluders leave out translucent faces; the seeds lie in free space.
// BrushPolygons on crafted brushes: duplicate sides, bevels, near-parallel planes.
#include "osgCamCtl/levels/BspLevelGeometry.h"

#include <gtest/gtest.h>

#include <osgDB/ReadFile>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>

#include "OpenArenaTestSupport.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/SceneCollision.h"
#include "osgCamCtl/levels/BrushPolygons.h"
#include "osgCamCtl/levels/BspRepair.h"
#include "osgCamCtl/levels/BspSpawnPoints.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"
#include "osgCamCtl/levels/Q3Flags.h"

using namespace openarena_test;
using osgCamCtl::BrushPolygons;
using osgCamCtl::BspLevelGeometry;
using osgCamCtl::Q3Contents;
using Volume = BspLevelGeometry::Volume;

namespace {

fs::path unpackedMap(const std::string& name) {
  return osgCamCtl::OpenArenaLevel(sharedLevelCache(), kPackageData).unpack(name).bsp;
}

BspLevelGeometry::Options packageOptions() {
  BspLevelGeometry::Options options;
  options.dataDir = kPackageData;
  return options;
}

// Directions spread evenly over the sphere (a Fibonacci lattice).
std::vector<Eigen::Vector3f> directions(int n) {
  std::vector<Eigen::Vector3f> out;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z);
    out.emplace_back(static_cast<float>(r * std::cos(golden * i)),
                     static_cast<float>(r * std::sin(golden * i)), static_cast<float>(z));
  }
  return out;
}

// Whether `point` (plugin frame) lies on a side of brush `b` whose shader is drawn.
bool onDrawnSide(const BspLevelGeometry& g, int b, const Eigen::Vector3f& point) {
  const osgCamCtl::BspLumps& lumps = g.lumps();
  const Eigen::Vector3f quake(point.x() / 0.0254f, -point.y() / 0.0254f, point.z() / 0.0254f);
  const osgCamCtl::BspLumps::Brush& brush = lumps.brushes[static_cast<std::size_t>(b)];
  for (int s = brush.firstSide; s < brush.firstSide + brush.sideCount; ++s) {
    const auto& side = lumps.brushSides[static_cast<std::size_t>(s)];
    const auto& plane = lumps.planes[static_cast<std::size_t>(side.plane)];
    if (std::abs(plane.normal.dot(quake) - plane.distance) < 0.5f && g.shader(side.shader).drawn())
      return true;
  }
  return false;
}

}  // namespace

TEST(BrushPolygons, ACubeWithBevelsAndADuplicateSideHasSixSquares) {
  std::vector<BrushPolygons::Plane> sides;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      sides.push_back({n, 64.0});  // the cube [-64, 64]³
    }
  sides.push_back(sides[0]);                                                       // a duplicate
  sides.push_back({Eigen::Vector3d(1, 1, 0).normalized(), 128 / std::sqrt(2.0)});  // edge bevel
  sides.push_back({Eigen::Vector3d(1, 1, 1).normalized(), 192 / std::sqrt(3.0)});  // corner
  // Nearly parallel to +x, 1e-7 rad off, just outside: it must not cut the +x face away.
  sides.push_back({Eigen::Vector3d(1, 1e-7, 0).normalized(), 64.001});
  const std::vector<BrushPolygons::Polygon> polygons = BrushPolygons::of(sides);
  ASSERT_EQ(polygons.size(), sides.size());
  for (int i = 0; i < 6; ++i) {
    ASSERT_EQ(polygons[static_cast<std::size_t>(i)].size(), 4u) << "side " << i;
    EXPECT_NEAR(BrushPolygons::width(polygons[static_cast<std::size_t>(i)]),
                128.0 * 128.0 / (128.0 * std::sqrt(2.0)), 1e-6);
    for (const Eigen::Vector3d& p : polygons[static_cast<std::size_t>(i)])
      EXPECT_NEAR(p.cwiseAbs().maxCoeff(), 64.0, 1e-6);
  }
  for (std::size_t i = 6; i < sides.size(); ++i) EXPECT_TRUE(polygons[i].empty()) << "side " << i;
  // A plane cutting the cube in half leaves a half cube: five sides and the cut.
  sides.resize(6);
  sides.push_back({Eigen::Vector3d(0, 0, 1), 0.0});
  const std::vector<BrushPolygons::Polygon> half = BrushPolygons::of(sides);
  EXPECT_TRUE(half[4].empty());  // +z lies wholly in front of the cut
  EXPECT_EQ(half[6].size(), 4u);
  for (const Eigen::Vector3d& p : half[0]) EXPECT_LE(p.z(), 1e-9);
}

// The brush collision against OSG's render triangles on oa_dm1, rays from every seed.
TEST(BspLevelGeometry, BrushCollisionDiffersFromOsgOnlyWhereTheContentsSaySo) {
  REQUIRE_OPENARENA_DATA();
  const fs::path bsp = unpackedMap("oa_dm1");
  const BspLevelGeometry geometry = BspLevelGeometry::read(bsp, packageOptions());
  osg::ref_ptr<osg::Node> plugin = osgDB::readRefNodeFile(bsp.string());
  ASSERT_TRUE(plugin);
  osgCamCtl::BspRepair::apply(*plugin);  // the curved surfaces once, as every loader reads them
  const camctl::CollisionScene brushes(geometry.collision());
  const camctl::CollisionScene osg(osgCamCtl::SceneCollision::triangles(*plugin));
  const camctl::CollisionScene faces(geometry.drawnFaces());
  const std::vector<Eigen::Vector3f> rays = directions(400);
  const float length = 60.0f, tolerance = 0.02f;  // metres
  std::map<std::string, int> outcome;
  int withFaces = 0;  // rays on which the brushes agree with the level's true face triangles
  for (const Eigen::Vector3f& seed : geometry.seeds()) {
    const Eigen::Vector3f from = seed + Eigen::Vector3f(0, 0, 0.66f);  // eye height
    for (const Eigen::Vector3f& d : rays) {
      const Eigen::Vector3f to = from + d * length;
      const camctl::RayHit b = brushes.closestHit(from, to), o = osg.closestHit(from, to),
                           f = faces.closestHit(from, to);
      const float tb = b.hit ? b.fraction * length : length;
      const float tOsg = o.hit ? o.fraction * length : length;
      const float tf = f.hit ? f.fraction * length : length;
      withFaces += std::abs(tb - tf) < tolerance;
      if (std::abs(tb - tOsg) < tolerance) {
        ++outcome["agree"];
      } else if (tOsg < tb) {  // OSG meets a triangle first: it must be one that does not block
        if (faces.distance(o.point, 0.05f) > 0.01f) {
          // The plugin draws every polygon face as a fan over its vertices; q3map2's merged
          // (meta) surfaces are not convex fans (their triangles are the mesh vertices), so
          // the plugin adds triangles where the level has no face.
          ++outcome["osg: triangle of no face (plugin's fan)"];
          continue;
        }
        const int face = geometry.drawnFaceIndices()[static_cast<std::size_t>(f.triangle)];
        const auto& record = geometry.lumps().faces[static_cast<std::size_t>(face)];
        const bool nonSolid =
            !geometry.shader(record.shader).solid(true) || !geometry.inCollisionModel(face);
        // A face that is solid but the side of no solid brush (a non-solid brush's
        // decoration, e.g. flames on nodrawnonsolid): the brush decides.
        const float toBrush = brushes.distance(o.point, 0.05f);
        const bool ofNoSolidBrush = record.type == osgCamCtl::BspLumps::Polygon && toBrush > 0.01f;
        // Or both hold the surface, within a centimetre, and the ray grazes it.
        ++outcome[nonSolid           ? "osg: non-solid face"
                  : ofNoSolidBrush   ? "osg: face of a non-solid brush"
                  : toBrush <= 0.01f ? "osg: grazes a brush side"
                                     : "osg: unexplained"];
      } else {  // our brushes block first: a clip brush, a side Quake does not draw, or a
                // face the plugin's fans miss
        const auto source = geometry.collisionSources()[static_cast<std::size_t>(b.triangle)];
        const bool isBrush = source.kind == BspLevelGeometry::Source::Brush;
        const bool clip = isBrush && geometry.volume(source.index) == Volume::PlayerClip;
        const bool undrawn = isBrush && !onDrawnSide(geometry, source.index, b.point);
        // Or the brush side is a real face of the level that the plugin's fans miss, or graze:
        // their triangles come within a centimetre of it, but not onto the ray.
        const bool onFace = faces.distance(b.point, 0.05f) < 0.01f;
        ++outcome[clip      ? "brush: clip"
                  : undrawn ? "brush: undrawn side"
                  : onFace  ? "brush: a face the plugin's fans miss or graze"
                            : "brush: unexplained"];
      }
    }
  }
  const int total = static_cast<int>(geometry.seeds().size() * rays.size());
  for (const auto& [what, n] : outcome) std::cout << what << ": " << n << " of " << total << "\n";
  std::cout << "brushes agree with the level's face triangles on " << withFaces << " of " << total
            << " rays\n";
  EXPECT_GT(outcome["agree"], total / 2);
  EXPECT_GT(withFaces, total * 80 / 100);
  EXPECT_GT(outcome["brush: clip"], 0);          // oa_dm1's clip brushes are met
  EXPECT_GT(outcome["osg: non-solid face"], 0);  // and its beams of light passed through
  EXPECT_LE(outcome["osg: unexplained"] + outcome["brush: unexplained"], total / 200)
      << "differences the contents do not explain";
}

// Brushes by what their flags say, against the lumps read straight from the file.
TEST(BspLevelGeometry, WaterFogTriggerAndClipBrushesAreInOrOutAsTheirFlagsSay) {
  REQUIRE_OPENARENA_DATA();
  for (const char* name : {"oa_dm1", "oa_dm7"}) {
    const fs::path bsp = unpackedMap(name);
    BspLevelGeometry::Options options = packageOptions();
    const BspLevelGeometry geometry = BspLevelGeometry::read(bsp, options);
    const RawBsp raw = readRawBsp(bsp);
    std::size_t water = 0, fog = 0, clip = 0;
    for (std::uint32_t contents : raw.brushContents) {
      water += !(contents & Q3Contents::Solid) && (contents & Q3Contents::Liquid);
      fog += !(contents & Q3Contents::Solid) && !(contents & Q3Contents::Liquid) &&
             (contents & Q3Contents::Fog);
      clip += !(contents & (Q3Contents::Solid | Q3Contents::Liquid | Q3Contents::Fog)) &&
              (contents & Q3Contents::PlayerClip);
    }
    std::cout << name << ": " << geometry.brushCount(Volume::Solid) << " solid, "
              << geometry.brushCount(Volume::PlayerClip) << " clip, "
              << geometry.brushCount(Volume::Liquid) << " liquid, "
              << geometry.brushCount(Volume::Fog) << " fog, "
              << geometry.brushCount(Volume::Trigger) << " trigger, "
              << geometry.brushCount(Volume::Other) << " other brushes\n";
    EXPECT_EQ(geometry.brushCount(Volume::Liquid), water) << name;
    EXPECT_EQ(geometry.brushCount(Volume::Fog), fog) << name;
    EXPECT_EQ(geometry.brushCount(Volume::PlayerClip), clip) << name;
    EXPECT_GT(geometry.brushCount(Volume::Solid), 300u) << name;
    // The collision is made of solid and clip brushes (and solid patches and meshes) only.
    std::map<Volume, std::size_t> triangles;
    for (const BspLevelGeometry::Source& s : geometry.collisionSources())
      if (s.kind == BspLevelGeometry::Source::Brush) ++triangles[geometry.volume(s.index)];
    EXPECT_GT(triangles[Volume::Solid], 0u);
    EXPECT_EQ(triangles[Volume::Liquid] + triangles[Volume::Fog] + triangles[Volume::Trigger] +
                  triangles[Volume::Other],
              0u)
        << name;
    // Without cameraClip the clip brushes' triangles go, and only those.
    options.cameraClip = false;
    const BspLevelGeometry unclipped = BspLevelGeometry::read(bsp, options);
    std::size_t unclippedClip = 0;
    for (const BspLevelGeometry::Source& s : unclipped.collisionSources())
      unclippedClip += s.kind == BspLevelGeometry::Source::Brush &&
                       unclipped.volume(s.index) == Volume::PlayerClip;
    EXPECT_EQ(unclippedClip, 0u);
    if (clip > 0) {
      EXPECT_GT(triangles[Volume::PlayerClip], 0u) << name;
    }
    EXPECT_EQ(unclipped.collision().triangleCount() + triangles[Volume::PlayerClip],
              geometry.collision().triangleCount())
        << name << " (no clip patches in these maps)";
  }
  // oa_dm7 holds water and fog, oa_dm1 a trigger_hurt, both clip brushes.
  const BspLevelGeometry dm7 = BspLevelGeometry::read(unpackedMap("oa_dm7"), packageOptions());
  EXPECT_GT(dm7.brushCount(Volume::Liquid), 0u);
  EXPECT_GT(dm7.brushCount(Volume::Fog), 0u);
  const BspLevelGeometry dm1 = BspLevelGeometry::read(unpackedMap("oa_dm1"), packageOptions());
  EXPECT_GT(dm1.brushCount(Volume::Trigger), 0u);
  EXPECT_GT(dm1.brushCount(Volume::PlayerClip), 0u);
}

TEST(BspLevelGeometry, OccludersAreTheOpaqueDrawnFaces) {
  REQUIRE_OPENARENA_DATA();
  const BspLevelGeometry geometry = BspLevelGeometry::read(unpackedMap("oa_dm1"), packageOptions());
  ASSERT_GT(geometry.scripts().size(), 1000u);  // OpenArena's scripts were read
  std::map<std::string, std::size_t> drawn, occluding;
  for (int face : geometry.drawnFaceIndices())
    ++drawn[geometry.lumps()
                .shaders[static_cast<std::size_t>(
                    geometry.lumps().faces[static_cast<std::size_t>(face)].shader)]
                .name];
  for (int face : geometry.occluderFaces())
    ++occluding[geometry.lumps()
                    .shaders[static_cast<std::size_t>(
                        geometry.lumps().faces[static_cast<std::size_t>(face)].shader)]
                    .name];
  // The beams of light blend (blendFunc add), the flames too: drawn, but seen through.
  for (const char* see : {"textures/sfx/beam_dusty2", "textures/sfx/beam", "textures/sfx/flame2"}) {
    EXPECT_GT(drawn[see], 0u) << see;
    EXPECT_EQ(occluding[see], 0u) << see;
  }
  EXPECT_EQ(occluding["textures/gothic_block/dark_block"],
            drawn["textures/gothic_block/dark_block"]);
  EXPECT_LT(geometry.occluders().triangleCount(), geometry.drawnFaces().triangleCount());
  EXPECT_GT(geometry.occluders().triangleCount(), geometry.drawnFaces().triangleCount() * 8 / 10);
}

TEST(BspLevelGeometry, SeedsLieInTheFreeSpaceInEitherFrame) {
  REQUIRE_OPENARENA_DATA();
  const fs::path bsp = unpackedMap("oa_dm1");
  BspLevelGeometry::Options options = packageOptions();
  const BspLevelGeometry plugin = BspLevelGeometry::read(bsp, options);
  options.frame = BspLevelGeometry::Frame::Level;
  const BspLevelGeometry level = BspLevelGeometry::read(bsp, options);
  ASSERT_GE(plugin.spawnSeeds(), 4u);
  EXPECT_GT(plugin.seeds().size(), plugin.spawnSeeds() + 10);  // items and weapons
  ASSERT_EQ(plugin.seeds().size(), level.seeds().size());
  const camctl::CollisionScene collision(plugin.collision());
  for (std::size_t i = 0; i < plugin.seeds().size(); ++i) {
    const Eigen::Vector3f& p = plugin.seeds()[i];
    EXPECT_TRUE(plugin.collision().bounds().contains(p)) << i;
    EXPECT_GT(collision.distance(p), 0.1f) << "seed " << i << " touches a wall";
    // The level frame mirrors y back.
    EXPECT_EQ(level.seeds()[i], Eigen::Vector3f(p.x(), -p.y(), p.z()));
  }
  const auto spawns = osgCamCtl::BspSpawnPoints::read(bsp);
  ASSERT_EQ(spawns.size(), plugin.spawnSeeds());
  EXPECT_NEAR((plugin.seeds()[0] - osgCamCtl::toEigen(osg::Vec3f(spawns[0].origin))).norm(), 0.0,
              1e-5);
  const Eigen::Vector3f& a = plugin.collision().bounds().min;
  const Eigen::Vector3f& b = level.collision().bounds().min;
  EXPECT_NEAR(a.x(), b.x(), 1e-4);
  EXPECT_NEAR(a.z(), b.z(), 1e-4);
  EXPECT_NEAR(-plugin.collision().bounds().max.y(), b.y(), 1e-4);
}

// Every level of the packages: brushes, patches and seeds read, and its spawn points stand
// clear of the brush collision.
TEST(BspLevelGeometry, EveryOpenArenaLevelReads) {
  REQUIRE_OPENARENA_DATA();
  const osgCamCtl::OpenArenaLevel levels(sharedLevelCache(), kPackageData);
  for (const std::string& name : levels.mapNames()) {
    const BspLevelGeometry geometry =
        BspLevelGeometry::read(levels.unpack(name).bsp, packageOptions());
    EXPECT_GT(geometry.brushCount(Volume::Solid), 20u) << name;
    EXPECT_GT(geometry.collision().triangleCount(), 200u) << name;
    EXPECT_GT(geometry.occluders().triangleCount(), 200u) << name;
    ASSERT_GT(geometry.spawnSeeds(), 0u) << name;
    const camctl::CollisionScene collision(geometry.collision());
    std::size_t clear = 0;
    for (std::size_t i = 0; i < geometry.spawnSeeds(); ++i)
      clear += collision.distance(geometry.seeds()[i] + Eigen::Vector3f(0, 0, 0.66f)) > 0.2f;
    EXPECT_GE(clear * 10, geometry.spawnSeeds() * 9) << name << ": spawn eyes inside a brush";
  }
}

TEST(BspLevelGeometry, ADamagedLevelIsAnErrorNamingIt) {
  TempFolder folder;
  const fs::path file = folder.path() / "broken.bsp";
  std::string bytes = "IBSP";
  bytes += std::string("\x2e\0\0\0", 4);
  bytes += std::string(17 * 8, '\x7f');  // every lump far outside the file
  std::ofstream(file, std::ios::binary) << bytes;
  try {
    BspLevelGeometry::read(file, packageOptions());
    ADD_FAILURE() << "accepted";
  } catch (const camctl::Error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lies outside the file"), std::string::npos) << e.what();
  }
}
