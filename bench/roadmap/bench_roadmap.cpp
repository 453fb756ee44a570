// bench_roadmap: thesis ch. 3 Table 1 for scene files — polygons, grid resolution,
// spheres, roadmap nodes, visibility distance, precomputation time, roadmap memory — plus
// the visibility rays per second, the share of rays the occupancy grid decides without
// Bullet, and the accuracy of the table: mean |p - p_ref| against a 1024-ray reference
// (no early-out, independent samples) on 500 random pairs within the visibility distance.
//
//   bench_roadmap [SCENE ...] [--dx X | --spheres N] [--rmin R] [--rmax R] [--rays N]
//                 [--early-out K] [--vis-distance F] [--threads T] [--seed S]
//                 [--scale S] [--reference-pairs P] [--reference-rays R] [--peer-pairs Q]
//                 [--out FILE] [--compare-bullet]
//
// SCENE: any file osgDB reads (.osgt, .osgb, .obj, ...), scaled by --scale, a folder (all
// .osgt/.osgb in it), or a Quake 3 level: a .bsp or "openarena:NAME" (BenchScenes.h), planned
// on its own geometry as the tools plan it — its brushes for collision, its opaque faces for
// the visibility rays, its spawn and item origins as seeds (the spheres they do not reach are
// dropped, "Dropped by the seed fill"). No scene: a built-in analytic town (boxes on a ground
// plane). --spheres N picks Δx per scene so that the
// roadmap has about N spheres (camctl::RoadmapBudget, as camctl-roadmap; not timed). --out
// writes the last scene's roadmap file. --compare-bullet also computes the visibility table with
// Bullet ray casts on the occupied stretches (the VisibilityRayCaster::Bullet setting) and
// reports its time and how many pairs differ.
//
// Ray casters on the same segments (all N rays of Q random pairs within the visibility
// distance, default Q = 20000): the grid caster the table uses, plain Bullet
// (CollisionScene::anyHit) and, when built with Embree (libembree-dev), Embree's
// rtcOccluded1 as the ceiling of CPU ray throughput; rays/s on all threads, the ratio
// Embree / grid, and how many answers differ from the grid's. Errors: one line on stderr,
// exit 2.
#include <osg/Notify>
#include <osgDB/ReadFile>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../common/BenchFormat.h"
#include "../common/BenchScenes.h"
#include "../common/VisibilityReference.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/ParallelFor.h"
#include "camctl/geometry/Shapes.h"
#include "camctl/planning/RoadmapBudget.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "camctl/planning/RoadmapFile.h"
#include "camctl/planning/VisibilityEstimator.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "osgCamCtl/SceneCollision.h"

#if CAMCTL_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

namespace fs = std::filesystem;

namespace {

struct Options {
  std::vector<std::string> scenes;
  std::optional<float> dx;
  std::size_t targetSpheres = 3000;
  float minRadius = 0.0f, maxRadius = 0.0f;
  std::uint32_t rays = 32, earlyOut = 8;
  float visibilityDistance = 1.0f;
  unsigned threads = 0;
  std::uint64_t seed = 1;
  float scale = 1.0f;
  std::size_t referencePairs = 500;
  std::uint32_t referenceRays = 1024;
  std::string out;
  bool compareBullet = false;
  std::size_t peerPairs = 20000;
};

// The options; -h prints the generated help and parse() returns nothing (exit 0).
std::optional<Options> parse(int argc, char** argv) {
  using camctl::cli::CliApp;
  Options o;
  CliApp app("bench_roadmap",
             "Thesis ch. 3 Table 1 for scene files, ray throughput and visibility error.");
  app.add_option("SCENE", o.scenes, "scene file or folder (default: the built-in analytic town)");
  constexpr double kBig = 1e9;
  float dx = 0.0f;
  CLI::Option* dxOption =
      CliApp::addValue(app, "--dx", CliApp::number(dx, 1e-6, kBig), "grid spacing Δx")
          ->type_name("X");
  CliApp::addValue(app, "--spheres", CliApp::integer(o.targetSpheres, 1, 100000000),
                   "pick Δx for about N spheres (default 3000)")
      ->type_name("N")
      ->excludes(dxOption);
  CliApp::addValue(app, "--rmin", CliApp::number(o.minRadius, 0.0, kBig),
                   "smallest sphere radius r_min (default: from Δx)")
      ->type_name("R");
  CliApp::addValue(app, "--rmax", CliApp::number(o.maxRadius, 0.0, kBig),
                   "largest sphere radius r_max (default 4·Δx)")
      ->type_name("R");
  CliApp::addValue(app, "--rays", CliApp::integer(o.rays, 1, 1 << 20),
                   "visibility rays per pair (default 32)")
      ->type_name("N");
  CliApp::addValue(app, "--early-out", CliApp::integer(o.earlyOut, 0, 1 << 20),
                   "rays before an all-agreeing pair is decided; 0: all (default 8)")
      ->type_name("K");
  CliApp::addValue(app, "--vis-distance", CliApp::number(o.visibilityDistance, 0.0, 1.0),
                   "visibility distance, share of the region's diagonal (default 1)")
      ->type_name("F");
  CliApp::addValue(app, "--threads", CliApp::integer(o.threads, 0, 4096),
                   "threads (default 0: all)")
      ->type_name("T");
  CliApp::addValue(app, "--seed", CliApp::integer(o.seed, 0, std::numeric_limits<long long>::max()),
                   "random seed (default 1)")
      ->type_name("S");
  CliApp::addValue(app, "--scale", CliApp::number(o.scale, 1e-9, kBig),
                   "scale of a scene other than a .bsp level (default 1)")
      ->type_name("S");
  CliApp::addValue(app, "--reference-pairs", CliApp::integer(o.referencePairs, 0, 100000000),
                   "pairs checked against the reference (default 500)")
      ->type_name("P");
  CliApp::addValue(app, "--reference-rays", CliApp::integer(o.referenceRays, 1, 1 << 24),
                   "rays of the reference estimate (default 1024)")
      ->type_name("R");
  CliApp::addValue(app, "--peer-pairs", CliApp::integer(o.peerPairs, 0, 100000000),
                   "pairs traced by every ray caster (default 20000)")
      ->type_name("Q");
  CliApp::addText(app, "--out", o.out, "write the last scene's roadmap")
      ->type_name("FILE.camroadmap");
  app.add_flag("--compare-bullet", o.compareBullet,
               "also compute the visibility table with Bullet ray casts");
  if (!app.parseOrPrintHelp(argc, argv)) return std::nullopt;
  if (dxOption->count() > 0) o.dx = dx;
  return o;
}

// Houses on a 200 x 200 ground: the analytic stand-in for the thesis' Town.
camctl::TriangleSoup analyticTown() {
  camctl::TriangleSoup soup;
  camctl::addQuad(soup, {0, 0, 0}, {100, 0, 0}, {0, 100, 0});
  std::mt19937 random(4);
  std::uniform_real_distribution<float> size(6, 18), height(4, 16);
  for (int x = -80; x <= 80; x += 32)
    for (int y = -80; y <= 80; y += 32) {
      const float w = size(random), d = size(random);
      camctl::addBox(soup, {x - w / 2, y - d / 2, 0}, {x + w / 2, y + d / 2, height(random)});
    }
  camctl::addQuad(soup, {0, 0, 25}, {100, 0, 0}, {0, 100, 0});  // a lid: closed airspace
  return soup;
}

camctl::RoadmapSettings settingsFor(const camctl::bench::PlanningScene& scene, const Options& o,
                                    float dx) {
  camctl::RoadmapSettings s = camctl::bench::sceneSettings(scene);
  s.cellSize = dx;
  s.minRadius = o.minRadius;
  s.maxRadius = o.maxRadius;
  s.visibilityRays = o.rays;
  s.earlyOutRays = std::min(o.earlyOut, o.rays);
  s.visibilityDistance = o.visibilityDistance;
  s.seed = o.seed;
  s.threads = o.threads;
  return s;
}

float cellSizeFor(const camctl::bench::PlanningScene& scene, const Options& o, std::size_t target) {
  return camctl::RoadmapBudget::cellSize(*scene.collision, settingsFor(scene, o, 1.0f), target);
}

#if CAMCTL_HAVE_EMBREE
// The scene's triangles in Embree (robust build, occlusion queries only).
class EmbreeScene {
 public:
  explicit EmbreeScene(const camctl::TriangleSoup& soup) {
    _device = rtcNewDevice(nullptr);
    if (!_device) throw camctl::Error("Embree: cannot create a device");
    _scene = rtcNewScene(_device);
    rtcSetSceneFlags(_scene, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry geometry = rtcNewGeometry(_device, RTC_GEOMETRY_TYPE_TRIANGLE);
    const auto vertices = soup.vertices();
    const auto indices = soup.indices();
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                          vertices.size()));
    for (std::size_t i = 0; i < vertices.size(); ++i)
      for (int k = 0; k < 3; ++k) v[3 * i + k] = vertices[i][k];
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0,
                                                             RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                             indices.size()));
    for (std::size_t i = 0; i < indices.size(); ++i)
      for (int k = 0; k < 3; ++k) t[3 * i + k] = static_cast<unsigned>(indices[i][k]);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(_scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(_scene);
  }
  ~EmbreeScene() {
    rtcReleaseScene(_scene);
    rtcReleaseDevice(_device);
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  bool occluded(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    ray.org_x = from.x();
    ray.org_y = from.y();
    ray.org_z = from.z();
    ray.dir_x = to.x() - from.x();
    ray.dir_y = to.y() - from.y();
    ray.dir_z = to.z() - from.z();
    ray.tnear = 0.0f;
    ray.tfar = 1.0f;
    ray.mask = ~0u;
    rtcOccluded1(_scene, &context, &ray);
    return ray.tfar < 0.0f;  // set to -inf on a hit
  }

 private:
  RTCDevice _device = nullptr;
  RTCScene _scene = nullptr;
};
#endif

struct Row {
  std::string name;
  std::size_t polygons = 0, occluders = 0;  // occluders: a level's opaque faces, else 0
  Eigen::Vector3f size = Eigen::Vector3f::Zero();
  Eigen::Vector3i grid = Eigen::Vector3i::Zero();
  float dx = 0.0f;
  std::size_t spheres = 0, nodes = 0, dropped = 0;
  double droppedShare = 0.0;
  float visibilityDistance = 0.0f, visibilityMetres = 0.0f;
  double seconds = 0.0, cpuSeconds = 0.0, sphereSeconds = 0.0, visibilitySeconds = 0.0;
  double bulletSeconds = 0.0, bulletCpuSeconds = 0.0;
  std::size_t bulletDiffering = 0;
  double bulletMaxDifference = 0.0;
  double memoryMB = 0.0;
  double raysPerSecond = 0.0, withoutBullet = 0.0, earlyOut = 0.0;
  std::uint64_t pairs = 0, rays = 0;
  double meanError = 0.0, partialError = 0.0;
  std::size_t sampled = 0, partialSampled = 0;
  // The same visibility segments through each ray caster (all threads).
  std::size_t peerRays = 0;
  double gridRate = 0.0, bulletRate = 0.0, embreeRate = 0.0;
  std::size_t embreeDiffers = 0, bulletDiffers = 0;
};

// Rays per second of the grid ray caster (as the table uses it), Bullet and Embree on the
// same segments: all rays of random pairs within the visibility distance.
void measureRayCasters(Row& row, const camctl::bench::PlanningScene& planning,
                       const camctl::Roadmap& roadmap, const Options& o, std::mt19937_64& random) {
  const camctl::CollisionScene& scene = planning.occluderScene();
  const auto spheres = roadmap.spheres();
  const float reach = roadmap.info().visibilityDistance;
  std::vector<camctl::Ray> rays;
  for (std::size_t tries = 0, pairs = 0;
       pairs < o.peerPairs && tries < 1000 * o.peerPairs && spheres.size() > 1; ++tries) {
    const auto i = static_cast<std::uint32_t>(random() % spheres.size());
    const auto j = static_cast<std::uint32_t>(random() % spheres.size());
    if (i == j || (spheres[i].center - spheres[j].center).norm() > reach) continue;
    const auto segments = camctl::VisibilityEstimator::segments(
        spheres[std::min(i, j)], spheres[std::max(i, j)], o.rays,
        camctl::VisibilityEstimator::pairSeed(o.seed, std::min(i, j), std::max(i, j)));
    rays.insert(rays.end(), segments.begin(), segments.end());
    ++pairs;
  }
  row.peerRays = rays.size();
  if (rays.empty()) return;
  auto time = [&](auto&& blocked, std::vector<char>& out) {
    out.assign(rays.size(), 0);
    const auto start = std::chrono::steady_clock::now();
    camctl::parallelFor(rays.size(), o.threads,
                        [&](std::size_t k) { out[k] = blocked(rays[k].from, rays[k].to); });
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s > 0 ? static_cast<double>(rays.size()) / s : 0.0;
  };
  const camctl::OccupancyGrid grid =
      camctl::RoadmapBuilder(*planning.collision, settingsFor(planning, o, row.dx), &scene)
          .visibilityGrid();
  const camctl::VisibilityEstimator estimator(scene, &grid);
  std::vector<char> gridHits, bulletHits;
  row.gridRate =
      time([&](const auto& a, const auto& b) { return estimator.blocked(a, b); }, gridHits);
  row.bulletRate =
      time([&](const auto& a, const auto& b) { return scene.anyHit(a, b); }, bulletHits);
  for (std::size_t k = 0; k < rays.size(); ++k) row.bulletDiffers += gridHits[k] != bulletHits[k];
#if CAMCTL_HAVE_EMBREE
  const EmbreeScene embree(scene.triangles());  // the occluders
  std::vector<char> embreeHits;
  row.embreeRate =
      time([&](const auto& a, const auto& b) { return embree.occluded(a, b); }, embreeHits);
  for (std::size_t k = 0; k < rays.size(); ++k) row.embreeDiffers += gridHits[k] != embreeHits[k];
#endif
}

// A level (planning.occluders set) is built on its brushes, its visibility estimated against
// its opaque faces, and its free space kept where its seeds reach.
Row measure(const std::string& name, const camctl::bench::PlanningScene& planning,
            const Options& o) {
  const camctl::CollisionScene& scene = *planning.collision;
  const camctl::CollisionScene& view = planning.occluderScene();
  Row row;
  row.name = name;
  row.polygons = scene.triangles().triangleCount();
  row.occluders = planning.occluders ? view.triangles().triangleCount() : 0;
  row.size = scene.bounds().size();
  row.dx = o.dx ? *o.dx : cellSizeFor(planning, o, o.targetSpheres);
  const camctl::RoadmapBuilder builder(scene, settingsFor(planning, o, row.dx), &view);

  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  const camctl::Roadmap roadmap = builder.build();
  row.cpuSeconds = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.compareBullet) {
    // The same visibility table with Bullet testing the occupied stretches of each ray.
    camctl::RoadmapSettings bullet = settingsFor(planning, o, row.dx);
    bullet.rayCaster = camctl::VisibilityRayCaster::Bullet;
    const auto bulletStart = std::chrono::steady_clock::now();
    const std::clock_t bulletCpu = std::clock();
    const camctl::RoadmapVisibility table =
        camctl::RoadmapBuilder(scene, bullet, &view).computeVisibility(roadmap.spheres());
    row.bulletCpuSeconds = static_cast<double>(std::clock() - bulletCpu) / CLOCKS_PER_SEC;
    row.bulletSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - bulletStart).count();
    for (std::uint32_t i = 0; i < roadmap.sphereCount(); ++i)
      for (std::uint32_t j = i + 1; j < roadmap.sphereCount(); ++j) {
        const double d = std::abs(table.probability(i, j) - roadmap.visibility().probability(i, j));
        row.bulletDiffering += d > 0.0;
        row.bulletMaxDifference = std::max(row.bulletMaxDifference, d);
      }
  }

  const camctl::RoadmapBuildInfo& info = roadmap.info();
  row.grid = info.gridResolution;
  row.spheres = roadmap.sphereCount();
  row.dropped = info.droppedSpheres;
  row.droppedShare = info.droppedVolumeShare;
  row.nodes = roadmap.nodeCount();
  row.visibilityDistance = o.visibilityDistance;
  row.visibilityMetres = info.visibilityDistance;
  row.sphereSeconds = info.sphereSeconds;
  row.visibilitySeconds = info.visibilitySeconds;
  row.memoryMB = static_cast<double>(roadmap.memoryBytes()) / (1024.0 * 1024.0);
  row.pairs = info.visibilityPairs;
  row.rays = info.rays;
  row.raysPerSecond = info.visibilitySeconds > 0 ? info.rays / info.visibilitySeconds : 0.0;
  row.withoutBullet = info.rays ? static_cast<double>(info.raysWithoutBullet) / info.rays : 0.0;
  row.earlyOut =
      info.visibilityPairs ? static_cast<double>(info.earlyOutPairs) / info.visibilityPairs : 0.0;

  // Accuracy: random pairs within the visibility distance against a reference estimate.
  std::mt19937_64 random(o.seed ^ 0xACC0ACC0ull);
  const camctl::OccupancyGrid grid = builder.visibilityGrid();
  const camctl::bench::VisibilityReference reference = camctl::bench::VisibilityReference::compute(
      roadmap, view, grid, o.referencePairs, o.referenceRays, o.seed, o.threads, random);
  const camctl::bench::VisibilityReference::Error error = reference.error(roadmap.visibility());
  row.meanError = error.mean;
  row.partialError = error.partial;
  row.sampled = error.pairs;
  row.partialSampled = error.partialPairs;

  measureRayCasters(row, planning, roadmap, o, random);

  if (!o.out.empty()) camctl::RoadmapFile::write(o.out, roadmap);
  return row;
}

using camctl::bench::fixed;

void printTable(const std::vector<Row>& rows, const Options& o) {
  std::vector<std::pair<std::string, std::vector<std::string>>> lines;
  auto add = [&](const std::string& label, auto&& cell) {
    std::vector<std::string> cells;
    for (const Row& r : rows) cells.push_back(cell(r));
    lines.emplace_back(label, cells);
  };
  add("Polygons", [](const Row& r) { return std::to_string(r.polygons); });
  add("… occluder triangles (a level's opaque faces)",
      [](const Row& r) { return r.occluders ? std::to_string(r.occluders) : std::string("="); });
  add("Scene size", [](const Row& r) {
    return fixed(r.size.x(), 1) + " x " + fixed(r.size.y(), 1) + " x " + fixed(r.size.z(), 1);
  });
  add("Grid resolution", [](const Row& r) {
    return std::to_string(r.grid.x()) + "x" + std::to_string(r.grid.y()) + "x" +
           std::to_string(r.grid.z());
  });
  add("Δx", [](const Row& r) { return fixed(r.dx, 3); });
  add("Spheres", [](const Row& r) { return std::to_string(r.spheres); });
  add("Dropped by the seed fill (volume share)", [](const Row& r) {
    return std::to_string(r.dropped) + " (" + fixed(100.0 * r.droppedShare, 0) + "%)";
  });
  add("Roadmap nodes", [](const Row& r) { return std::to_string(r.nodes); });
  add("Visibility distance", [](const Row& r) {
    return fixed(100.0 * r.visibilityDistance, 0) + "% (" + fixed(r.visibilityMetres, 1) + ")";
  });
  add("Precomputation [sec.]", [](const Row& r) { return fixed(r.seconds, 2); });
  add("Precomputation CPU [sec.]", [](const Row& r) { return fixed(r.cpuSeconds, 2); });
  add("… spheres / visibility [sec.]", [](const Row& r) {
    return fixed(r.sphereSeconds, 2) + " / " + fixed(r.visibilitySeconds, 2);
  });
  if (o.compareBullet) {
    add("Visibility with Bullet rays [sec.] (CPU)", [](const Row& r) {
      return fixed(r.bulletSeconds, 2) + " (" + fixed(r.bulletCpuSeconds, 2) + "), " +
             std::to_string(r.bulletDiffering) + " pairs differ, by ≤ " +
             fixed(r.bulletMaxDifference, 3);
    });
  }
  add("Memory roadmap [MB]", [](const Row& r) { return fixed(r.memoryMB, 2); });
  add("MB per 1000 spheres", [](const Row& r) {
    return fixed(r.spheres ? 1000.0 * r.memoryMB / static_cast<double>(r.spheres) : 0.0, 2);
  });
  add("Sphere pairs", [](const Row& r) { return std::to_string(r.pairs); });
  add("Rays", [](const Row& r) { return std::to_string(r.rays); });
  add("Rays/s [M]", [](const Row& r) { return fixed(r.raysPerSecond / 1e6, 2); });
  add("Rays decided without Bullet",
      [](const Row& r) { return fixed(100.0 * r.withoutBullet, 1) + "%"; });
  add("Pairs decided by early-out",
      [](const Row& r) { return fixed(100.0 * r.earlyOut, 1) + "%"; });
  add("Same segments, M rays/s: grid / Bullet / Embree", [](const Row& r) {
    return fixed(r.gridRate / 1e6, 2) + " / " + fixed(r.bulletRate / 1e6, 2) + " / " +
           (r.embreeRate > 0 ? fixed(r.embreeRate / 1e6, 2) : std::string("n/a"));
  });
  add("… Embree / grid ratio; answers differing from grid", [](const Row& r) {
    return (r.embreeRate > 0 ? fixed(r.embreeRate / r.gridRate, 2) + "x" : std::string("n/a")) +
           "; Bullet " + std::to_string(r.bulletDiffers) + ", Embree " +
           std::to_string(r.embreeDiffers) + " of " + std::to_string(r.peerRays);
  });
  add("Mean abs(p - p_ref)", [](const Row& r) {
    return fixed(r.meanError, 4) + " (" + std::to_string(r.sampled) + " pairs)";
  });
  add("… on partially visible pairs", [](const Row& r) {
    return fixed(r.partialError, 4) + " (" + std::to_string(r.partialSampled) + ")";
  });

  std::cout << "\nRoadmap precomputation (thesis ch. 3 Table 1), " << o.rays
            << " rays/pair, early-out " << o.earlyOut << ", "
            << camctl::resolveThreadCount(o.threads) << " threads, reference " << o.referenceRays
            << " rays\n\n| Environment |";
  for (const Row& r : rows) std::cout << ' ' << r.name << " |";
  std::cout << "\n|---|";
  for (std::size_t i = 0; i < rows.size(); ++i) std::cout << "---|";
  std::cout << '\n';
  for (const auto& [label, cells] : lines) {
    std::cout << "| " << label << " |";
    for (const std::string& c : cells) std::cout << ' ' << c << " |";
    std::cout << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("bench_roadmap", [&] {
    osg::setNotifyLevel(osg::WARN);
    const std::optional<Options> o = parse(argc, argv);
    if (!o) return 0;
    std::vector<Row> rows;
    const std::vector<std::string> scenes = camctl::bench::expandScenes(o->scenes);
    if (scenes.empty()) {
      camctl::bench::PlanningScene town;
      town.collision = std::make_shared<const camctl::CollisionScene>(analyticTown());
      rows.push_back(measure("analytic town", town, *o));
    } else {
      for (const std::string& path : scenes) {
        std::cerr << "bench_roadmap: " << path << " ...\n";
        rows.push_back(measure(fs::path(path).stem().string(),
                               camctl::bench::loadPlanningScene(path, o->scale), *o));
      }
    }
    printTable(rows, *o);
    return 0;
  });
}
