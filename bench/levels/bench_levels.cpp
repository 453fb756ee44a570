// bench_levels — issue #18's free-space Must on every OpenArena map: for each map that loads,
// the seeded roadmap on the level's own geometry (brushes, opaque faces, spawn and item
// origins: BenchScenes.h's loadPlanningScene, as the tools plan it) for a sphere budget, and
//   - brushes (all, solid), collision and occluder triangles, seeds (spawn points);
//   - Δx (camctl::RoadmapBudget), spheres, spheres dropped by the seed fill and their volume
//     share, seeds that reached no sphere;
//   - the spheres connected through portals to the spawn points' spheres (camctl::SeedFill from
//     the spawn points alone; all seeds on a map without info_player_* spawns) that reach the
//     roadmap region's faces (the collision scene's box, touchingTheBox): the void outside a
//     sealed level (Must: 0 on every map), with the faces they reach; in brackets the same
//     count over all kept spheres (items' seeds too);
//   - build time (sphere placement / visibility table, as stored in the roadmap) and the time of
//     this run's Δx search and build (0 when read from the cache).
// A map that fails to load is listed with its error and does not stop the run.
//
//   bench_levels [MAP ...] [--spheres N] [--vis-distance F] [--cache DIR] [--threads T]
//
// MAP: an OpenArena map name (oa_dm1), "all" (the default: every map of the data), or a .bsp.
#include <osg/Notify>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "../common/BenchFormat.h"
#include "../common/BenchScenes.h"
#include "camctl/geometry/ParallelFor.h"
#include "camctl/planning/RoadmapBudget.h"
#include "camctl/planning/SeedFill.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "osgCamCtl/levels/BspLevelGeometry.h"

namespace fs = std::filesystem;

namespace {

struct Options {
  std::vector<std::string> maps;
  std::size_t spheres = 3000;
  float visibilityDistance = 1.0f;
  std::string cache;
  unsigned threads = 0;
};

std::optional<Options> parse(int argc, char** argv) {
  using camctl::cli::CliApp;
  Options o;
  CliApp app("bench_levels",
             "The seeded roadmap of every OpenArena map on its own geometry: spheres, dropped "
             "share, spawn-connected spheres touching the level's box, build time.");
  app.add_option("MAP", o.maps, "map name, .bsp file or 'all' (default: all)");
  CliApp::addValue(app, "--spheres", CliApp::integer(o.spheres, 10, 1000000),
                   "sphere budget (default 3000)")
      ->type_name("N");
  CliApp::addValue(app, "--vis-distance", CliApp::number(o.visibilityDistance, 0.0, 1.0),
                   "visibility distance, share of the region's diagonal (default 1)")
      ->type_name("F");
  CliApp::addText(app, "--cache", o.cache, "roadmap cache folder")->type_name("DIR");
  CliApp::addValue(app, "--threads", CliApp::integer(o.threads, 0, 4096),
                   "threads (default 0: all)")
      ->type_name("T");
  if (!app.parseOrPrintHelp(argc, argv)) return std::nullopt;
  if (o.maps.empty()) o.maps.push_back("all");
  return o;
}

struct Row {
  std::string map, error;
  std::size_t brushes = 0, solid = 0, collision = 0, occluders = 0, seeds = 0, spawns = 0;
  float dx = 0.0f;
  std::size_t spheres = 0, dropped = 0, unreached = 0, spawnConnected = 0, touching = 0,
              keptTouching = 0;
  std::string touchingFaces;  // of the spawn-connected spheres touching the box
  // Spawn points in no sphere (the fill starts from the nearest within seedReach()), and the
  // touching count from the spawn points inside spheres alone.
  std::size_t looseSpawns = 0, strictTouching = 0;
  double droppedShare = 0.0, sphereSeconds = 0.0, visibilitySeconds = 0.0, runSeconds = 0.0;
};

// The spheres reaching a face of `box` (within `margin`, for rounding), and how many reach
// each face (−x, +x, −y, +y, −z, +z). A sphere's radius is at most its clearance, so a sphere
// inside a sealed hull stops short of the hull's outer faces, where the level's box lies; one
// in the void between the hull and the box reaches the box (its outermost cells' centres lie
// Δx/2 from the faces, their spheres' radii are at least that).
struct Touching {
  std::size_t spheres = 0;
  std::array<std::size_t, 6> faces{};
  std::string facesText() const {
    static constexpr const char* kNames[6] = {"-x", "+x", "-y", "+y", "-z", "+z"};
    std::string text;
    for (int f = 0; f < 6; ++f)
      if (faces[f])
        text += (text.empty() ? "" : " ") + std::string(kNames[f]) + ":" + std::to_string(faces[f]);
    return text;
  }
};

Touching touchingTheBox(const std::vector<camctl::Sphere>& spheres, const camctl::Aabb& box,
                        float margin) {
  Touching t;
  for (const camctl::Sphere& s : spheres) {
    bool any = false;
    for (int k = 0; k < 3; ++k) {
      const bool low = s.center[k] - s.radius - margin <= box.min[k];
      const bool high = s.center[k] + s.radius + margin >= box.max[k];
      t.faces[2 * k] += low, t.faces[2 * k + 1] += high;
      any = any || low || high;
    }
    t.spheres += any;
  }
  return t;
}

Row measure(const std::string& bsp, const Options& o) {
  Row row;
  row.map = fs::path(bsp).stem().string();
  const osgCamCtl::BspLevelGeometry level = osgCamCtl::BspLevelGeometry::read(bsp);
  const camctl::bench::PlanningScene planning = camctl::bench::PlanningScene::ofLevel(level);
  row.brushes = level.lumps().brushes.size();
  row.solid = level.brushCount(osgCamCtl::BspLevelGeometry::Volume::Solid);
  row.collision = planning.collision->triangles().triangleCount();
  row.occluders = planning.occluders->triangles().triangleCount();
  row.seeds = planning.seeds.size();
  row.spawns = planning.spawnSeeds;

  const auto start = std::chrono::steady_clock::now();
  // The key bench_transitions uses for the same roadmap (full visibility distance), so one
  // --cache serves both.
  const std::string key =
      std::to_string(o.spheres) +
      (o.visibilityDistance == 1.0f ? "" : "-vis" + std::to_string(o.visibilityDistance));
  const auto roadmap = camctl::bench::cachedRoadmap(
      bsp, planning, o.cache, key,
      [&] {
        camctl::RoadmapSettings settings = camctl::bench::sceneSettings(planning);
        settings.threads = o.threads;
        settings.visibilityDistance = o.visibilityDistance;
        settings.cellSize =
            camctl::RoadmapBudget::cellSize(*planning.collision, settings, o.spheres);
        return settings;
      },
      "bench_levels");
  row.runSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const camctl::RoadmapBuildInfo& info = roadmap->info();
  row.dx = info.settings.cellSize;
  row.spheres = roadmap->sphereCount();
  row.dropped = info.droppedSpheres;
  row.droppedShare = info.droppedVolumeShare;
  row.unreached = info.unreachedSeeds.size();
  row.sphereSeconds = info.sphereSeconds;
  row.visibilitySeconds = info.visibilitySeconds;

  // The part of the kept free space the spawn points reach, and how much of it touches the
  // region's faces (RoadmapBuilder embeds the collision scene's bounds unless told otherwise).
  const std::vector<camctl::Sphere> spheres(roadmap->spheres().begin(), roadmap->spheres().end());
  const std::span<const Eigen::Vector3f> spawns(planning.seeds.data(), planning.spawnSeeds);
  const std::vector<camctl::Sphere> reached =
      spawns.empty() ? spheres
                     : camctl::SeedFill::apply(spheres, spawns, info.settings.seedReach(),
                                               planning.collision.get())
                           .kept;
  row.spawnConnected = reached.size();
  const camctl::Aabb region = info.settings.bounds.value_or(planning.collision->bounds());
  const Touching touching = touchingTheBox(reached, region, 1e-3f * row.dx);
  row.touching = touching.spheres;
  row.touchingFaces = touching.facesText();
  row.keptTouching = touchingTheBox(spheres, region, 1e-3f * row.dx).spheres;
  std::vector<Eigen::Vector3f> inside;
  for (const Eigen::Vector3f& p : spawns)
    if (roadmap->containingSpheres(p).empty())
      ++row.looseSpawns;
    else
      inside.push_back(p);
  if (!inside.empty())
    row.strictTouching =
        touchingTheBox(camctl::SeedFill::apply(spheres, inside, 0.0f).kept, region, 1e-3f * row.dx)
            .spheres;
  return row;
}

using camctl::bench::fixed;

void print(const std::vector<Row>& rows, const Options& o) {
  std::cout
      << "\n### Seeded roadmaps of the OpenArena maps (" << o.spheres << "-sphere budget, "
      << fixed(100.0 * o.visibilityDistance, 0) << " % visibility distance, "
      << camctl::resolveThreadCount(o.threads) << " threads)\n\n"
      << "| Map | Brushes (solid) | Collision / occluder triangles | Seeds (spawns) | Δx | "
         "Spheres | Dropped (volume) | Unreached seeds | Spawns in no sphere | Spawn-connected | "
         "Touching the box (all kept) | … from spawns in spheres | Spheres / visibility [s] | This "
         "run [s] |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::size_t loaded = 0, failing = 0;
  for (const Row& r : rows) {
    if (!r.error.empty()) {
      std::cout << "| " << r.map << " | not loaded: " << r.error << " |||||||||||||\n";
      continue;
    }
    ++loaded;
    failing += r.touching > 0;
    std::cout << "| " << r.map << " | " << r.brushes << " (" << r.solid << ") | " << r.collision
              << " / " << r.occluders << " | " << r.seeds << " (" << r.spawns << ") | "
              << fixed(r.dx, 3) << " | " << r.spheres << " | " << r.dropped << " ("
              << fixed(100.0 * r.droppedShare, 0) << " %) | " << r.unreached << " | "
              << r.looseSpawns << " | " << r.spawnConnected << " | " << r.touching << " ("
              << r.keptTouching << ")" << (r.touchingFaces.empty() ? "" : " " + r.touchingFaces)
              << " | " << r.strictTouching << " | " << fixed(r.sphereSeconds, 2) << " / "
              << fixed(r.visibilitySeconds, 2) << " | " << fixed(r.runSeconds, 1) << " |\n";
  }
  std::cout << "\n"
            << loaded << " of " << rows.size() << " maps loaded; Must (no spawn-connected "
            << "sphere touches the box on any loaded map): " << (failing == 0 ? "yes" : "no")
            << " (" << failing << " maps fail)\n";
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("bench_levels", [&] {
    osg::setNotifyLevel(osg::WARN);
    const std::optional<Options> o = parse(argc, argv);
    if (!o) return 0;
    std::vector<std::string> files;
    for (const std::string& m : o->maps) {
      const std::vector<std::string> found =
          camctl::bench::expandScenes({fs::path(m).extension() == ".bsp" ? m : "openarena:" + m});
      files.insert(files.end(), found.begin(), found.end());
    }
    std::vector<Row> rows;
    for (const std::string& bsp : files) {
      std::cerr << "bench_levels: " << bsp << " ...\n";
      try {
        rows.push_back(measure(bsp, *o));
      } catch (const camctl::Error& e) {
        Row failed;
        failed.map = fs::path(bsp).stem().string();
        failed.error = e.what();
        rows.push_back(failed);
      }
    }
    print(rows, *o);
    return 0;
  });
}
