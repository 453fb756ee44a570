// bench_dynamic: the dynamic scenarios of thesis ch. 3 §4 (Fig. 16–19) with real Bullet
// worlds, per scenario: the share of frames the focus was hidden, collisions and jumps per
// camera, the dynamic planner's replanning latency (median, 99th percentile; wall clock
// and planning-thread CPU), the per-frame cost of the follow camera (main-thread local
// model + planning-thread CPU, per frame) and the incremental occluder update per occluder
// per frame (DynamicOccluders::update, thread CPU). Then the must-check rows.
//
//   bench_dynamic [SCENE...] [--spheres N] [--trials T] [--seed S] [--cache DIR]
//                 [--pace SECONDS] [--blocks N] [--no-hall] [--maps exact|spheres|none]
//
// Scenarios: the analytic divided hall (door closing mid-transition, Fig. 17; a U-shaped
// block near the focus, Fig. 12; blocks, Fig. 16) and the platform hall (avatar dash,
// Fig. 18–19), then per SCENE (default media/scenes/arena.osgt) on a roadmap of about N
// spheres (default 2000): T transitions through Bullet-driven blocks between random free
// points, and T avatar dashes along random shortest routes with the follow camera, with and
// without risk prediction. Frames are 1/30 s of simulation time; --pace is the wall time
// slept per frame (default 1/30: real time, so the planner thread's latency counts as it
// would in an application).
// The crossings' planner refines with ray-cast occlusion maps that see the blocks, the door
// and the U's three boxes exactly (ch. 3 §3.2 "Extended Path Smoothing"); --maps spheres
// gives the maps the occluders' bounding spheres instead, --maps none plans without maps
// (no refinement), to compare.
#include <osgDB/ReadFile>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <sstream>

#include "../common/BenchFormat.h"
#include "../common/BenchScenes.h"
#include "../common/SceneBenchOptions.h"
#include "camctl/planning/RoadmapBudget.h"
#include "camctl/planning/RoadmapFile.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "common/ValueParsers.h"
#include "scenarios/CrossingScenario.h"
#include "scenarios/DashScenario.h"
#include "scenarios/HallScenarios.h"
#include "scenarios/Halls.h"
#include "scenarios/Latency.h"

namespace fs = std::filesystem;
using namespace camctl::scenarios;
using camctl::cli::parseChoice;
using Eigen::Vector3f;

namespace {

struct Options : camctl::bench::SceneBenchOptions {
  Options() : SceneBenchOptions(2000, 1) {}
  int trials = 3;
  double pace = 1.0 / 30.0;
  int blocks = 8;
  bool hall = true;
  CrossingSpec::Maps maps = CrossingSpec::Maps::ExactShapes;
};

// Returns nullopt for --help (printed).
std::optional<Options> parse(int argc, char** argv) {
  Options o;
  std::string maps;
  using camctl::cli::CliApp;
  CliApp app("bench_dynamic",
             "The dynamic scenarios of thesis ch. 3 §4 (Fig. 16-19) with real Bullet "
             "worlds, as markdown tables.");
  o.define(app, "scenes to run (default media/scenes/arena.osgt)");
  CliApp::addValue(app, "--trials", CliApp::integer(o.trials, 0, 10000),
                   "trials per scenario, 0..10000 (default 3)")
      ->type_name("N");
  CliApp::addValue(app, "--pace", CliApp::number(o.pace, 0.0, 1.0),
                   "seconds per simulated frame, 0..1 (default 1/30)")
      ->type_name("S");
  CliApp::addValue(app, "--blocks", CliApp::integer(o.blocks, 0, 1000),
                   "falling blocks, 0..1000 (default 8)")
      ->type_name("N");
  bool noHall = false;
  app.add_flag("--no-hall", noHall, "skip the analytic halls");
  app.add_option("--maps", maps, "occlusion maps of the occluders (default exact)")
      ->type_name("exact|spheres|none");
  if (!app.parseOrPrintHelp(argc, argv)) return std::nullopt;
  o.hall = !noHall;
  if (app.count("--maps")) {
    const std::string_view m = parseChoice("--maps", maps, {"exact", "spheres", "none"});
    o.maps = m == "exact"     ? CrossingSpec::Maps::ExactShapes
             : m == "spheres" ? CrossingSpec::Maps::BoundingSpheres
                              : CrossingSpec::Maps::None;
  }
  if (o.scenes.empty() && o.trials > 0)
    o.scenes.push_back(std::string(CAMCTL_SOURCE_DIR).append("/media/scenes/arena.osgt"));
  return o;
}

using camctl::bench::fixed;

// One table row: a camera (or planner) in a scenario, summed over its trials.
struct Row {
  std::string scenario, camera;
  CameraRecord total;
  std::vector<camctl::DynamicPlanner::PlanTiming> plans;
  double followMs = 0.0, followMainMs = 0.0;  // per frame, averaged over trials
  double occluderMs = 0.0;                    // per occluder per frame, max over trials
  int trials = 0, arrived = 0;
  std::size_t spheres = 0;
  bool planner = false;  // a row of the camera the planner drives
  bool follow = false;
};

void add(Row& row, const CameraRecord& c) {
  row.total.frames += c.frames;
  row.total.occluded += c.occluded;
  row.total.collisions += c.collisions;
  row.total.jumps += c.jumps;
  row.total.maxStep = std::max(row.total.maxStep, c.maxStep);
  row.total.minClearance = std::min(row.total.minClearance, c.minClearance);
}

// Rows keyed by scenario and camera, in insertion order.
struct Table {
  std::vector<Row> rows;
  Row& at(const std::string& scenario, const std::string& camera) {
    for (Row& r : rows)
      if (r.scenario == scenario && r.camera == camera) return r;
    Row row;
    row.scenario = scenario;
    row.camera = camera;
    rows.push_back(std::move(row));
    return rows.back();
  }
  void addResult(const std::string& scenario, const ScenarioResult& r, std::size_t spheres,
                 bool followScenario) {
    if (!r.error.empty()) std::cerr << "bench_dynamic: " << scenario << ": " << r.error << "\n";
    for (std::size_t k = 0; k < r.cameras.size(); ++k) {
      Row& row = at(scenario, r.cameras[k].name);
      add(row, r.cameras[k]);
      row.spheres = spheres;
      ++row.trials;
      if (k != 0) continue;
      row.planner = true;
      row.follow = followScenario;
      row.plans.insert(row.plans.end(), r.plans.begin(), r.plans.end());
      if (r.arrived) ++row.arrived;
      row.followMs += r.followCpuMsPerFrame;
      row.followMainMs += r.followMainCpuMsPerFrame;
      row.occluderMs = std::max(row.occluderMs, r.occluderUpdateMs);
    }
  }
};

// A .bsp level: its brushes are the scene, the roadmap's visibility is from its opaque faces
// and its free space is what its seeds reach (BenchScenes.h).
Level sceneLevel(const std::string& path, const Options& o) {
  const camctl::bench::PlanningScene planning = camctl::bench::loadPlanningScene(path);
  Level level;
  level.scene = planning.collision;
  level.roadmap = camctl::bench::cachedRoadmap(
      path, planning, o.cache, std::to_string(o.spheres),
      [&] {
        camctl::RoadmapSettings settings = camctl::bench::sceneSettings(planning);
        settings.cellSize = camctl::RoadmapBudget::cellSize(*level.scene, settings, o.spheres);
        return settings;
      },
      "bench_dynamic");
  return level;
}

void runHalls(Table& table, const Options& o) {
  const Level hall = hallLevel(dividedHall(4.0f, false));
  const std::size_t spheres = hall.roadmap->sphereCount();
  // Fig. 17: the door closes the short way round the west end 0.2–0.6 s into the flight.
  CrossingSpec door = doorCrossing();
  door.pace = o.pace;
  door.maps = o.maps;
  table.addResult("hall: door closes (Fig. 17)", runCrossing(hall, door), spheres, false);

  // Fig. 12: a U-shaped block (three boxes) stands 2.5 in front of the focus, south-west of
  // the wall, its opening toward the north side, which the camera crosses from west to east.
  CrossingSpec u;
  u.start = {2, 10, 2};
  u.end = {22, 10, 2};
  u.focus = {3, 4, 2};
  u.pace = o.pace;
  u.maps = o.maps;
  {
    const Vector3f toward = (Vector3f(8.5f, 10, 2) - u.focus).normalized();
    Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
    pose.translation() = u.focus + 2.5f * toward;
    pose.rotate(Eigen::AngleAxisf(std::atan2(toward.y(), toward.x()), Vector3f::UnitZ()));
    const auto part = [](float y, float z) {
      Eigen::Isometry3f p = Eigen::Isometry3f::Identity();
      p.translation() = Vector3f(0, y, z);
      return p;
    };
    const camctl::Occluder parts[] = {
        camctl::Occluder::box({0.1f, 0.45f, 1.2f}, part(-0.75f, 0.0f)),
        camctl::Occluder::box({0.1f, 0.45f, 1.2f}, part(0.75f, 0.0f)),
        camctl::Occluder::box({0.1f, 1.2f, 0.2f}, part(0.0f, -1.0f))};
    u.shapes.push_back(camctl::Occluder::compound(parts, pose));
  }
  table.addResult("hall: U block (Fig. 12)", runCrossing(hall, u), spheres, false);

  // Fig. 16: blocks south of the wall, the camera along the south side.
  for (int t = 0; t < std::max(1, o.trials); ++t) {
    CrossingSpec blocks = blockCrossing(
        std::min(o.blocks, 8), static_cast<std::uint32_t>(o.seed + static_cast<std::uint64_t>(t)));
    blocks.pace = o.pace;
    blocks.maps = o.maps;
    table.addResult("hall: Bullet blocks (Fig. 16)", runCrossing(hall, blocks), spheres, false);
  }

  // Fig. 18–19: the dash round the wall's end and up onto the platforms.
  const Level platforms = hallLevel(dividedHall(6.0f, true));
  for (bool risk : {false, true}) {
    DashSpec dash;
    dash.route = dashRoute();
    dash.riskPrediction = risk;
    dash.pace = o.pace;
    table.addResult("platform hall: dash (Fig. 18–19)", runDash(platforms, dash),
                    platforms.roadmap->sphereCount(), true);
  }
}

void runScene(Table& table, const std::string& path, const Options& o) {
  const Level level = sceneLevel(path, o);
  const std::string name = fs::path(path).stem().string();
  const std::size_t spheres = level.roadmap->sphereCount();
  const float cell = level.roadmap->info().settings.cellSize;
  camctl::PlannerSettings plain;
  plain.cameraRadius = 0.1f * cell;
  plain.alpha = 0.0f;
  plain.refine = false;
  const camctl::TransitionPlanner shortest(level.roadmap, plain, nullptr);
  const auto& free = shortest.coarsePlanner().freeRoadmap();
  const std::vector<std::uint32_t> reachable =
      camctl::bench::largestComponent(shortest.coarsePlanner());
  if (reachable.empty()) throw camctl::Error("scene '" + path + "' has no usable free sphere");
  std::mt19937_64 random(o.seed);
  std::uniform_int_distribution<std::size_t> pick(0, reachable.size() - 1);
  const auto sphereCenter = [&] {
    return Vector3f(free.spheres()[reachable[pick(random)]].center);
  };
  // Two free points at least `apart` away from each other (the best of 50 draws otherwise).
  const auto farPair = [&](float apart) {
    std::pair<Vector3f, Vector3f> best{sphereCenter(), sphereCenter()};
    for (int k = 0; k < 50 && (best.first - best.second).norm() < apart; ++k) {
      const Vector3f a = sphereCenter(), b = sphereCenter();
      if ((a - b).norm() > (best.first - best.second).norm()) best = {a, b};
    }
    return best;
  };
  const float size = level.scene->bounds().size().maxCoeff();
  const float crossingSpeed = 2.0f * cell / 0.25f;  // about 8 cells per second
  for (int t = 0; t < o.trials; ++t) {
    // Fig. 16: a transition through Bullet blocks moving round the middle of the way. Where
    // the blocks find no free place round the middle (a way along a wall), a new way is drawn.
    for (int draw = 0; draw < 5; ++draw) {
      const auto [start, end] = farPair(0.4f * size);
      CrossingSpec blocks;
      blocks.start = start;
      blocks.end = end;
      blocks.focus = sphereCenter();
      blocks.speed = crossingSpeed;
      blocks.cameraRadius = 0.1f * cell;
      blocks.pace = o.pace;
      blocks.maxSeconds = 60.0;
      const Vector3f middle = 0.5f * (start + end);
      const Vector3f reach = (end - start).cwiseAbs() * 0.3f + Vector3f::Constant(3.0f * cell);
      blocks.blocks.count = o.blocks;
      blocks.blocks.halfExtents = Vector3f::Constant(1.2f * cell);
      blocks.blocks.speed = 0.25f * blocks.speed;
      blocks.blocks.region.min = middle - reach;
      blocks.blocks.region.max = middle + reach;
      blocks.blocks.seed =
          static_cast<std::uint32_t>(o.seed * 7919 + static_cast<std::uint64_t>(t));
      blocks.occluderMargin = 0.5f * cell;
      blocks.maps = o.maps;
      try {
        table.addResult(name + ": Bullet blocks (Fig. 16)", runCrossing(level, blocks), spheres,
                        false);
        break;
      } catch (const camctl::Error& e) {
        std::cerr << "bench_dynamic: " << name << " blocks trial " << t << ", way " << draw
                  << " dropped: " << e.what() << "\n";
      }
    }

    // Fig. 18–19: the avatar dashes along the shortest route between two far free points.
    const auto [from, to] = farPair(0.5f * size);
    const camctl::TransitionPlan route = shortest.plan({from, to, to});
    std::vector<Vector3f> points;
    for (const camctl::PathSample& p : route.path.samples(2.0f * cell))
      points.push_back(p.position);
    if (points.size() < 2) continue;
    for (bool risk : {false, true}) {
      DashSpec dash;
      dash.route = points;
      dash.avatarSpeed = 1.25 * crossingSpeed;
      dash.cameraSpeed = 2.0 * crossingSpeed;
      dash.cameraRadius = 0.1f * cell;
      dash.followDistance = 6.0 * cell;
      dash.jumpThreshold = 2.0 * cell;
      dash.riskPrediction = risk;
      dash.pace = o.pace;
      table.addResult(name + ": avatar dash (Fig. 18–19)", runDash(level, dash), spheres, true);
    }
  }
}

void print(const Table& table, CrossingSpec::Maps maps) {
  std::cout << "### Dynamic scenarios, ch. 3 §4 (per scenario and camera; frames at 30 Hz)\n\n"
            << "Crossings: the planner's occlusion maps see the occluders as "
            << (maps == CrossingSpec::Maps::ExactShapes       ? "their exact boxes"
                : maps == CrossingSpec::Maps::BoundingSpheres ? "their bounding spheres"
                                                              : "nothing (no maps, no refinement)")
            << " (--maps).\n\n"
            << "| scenario | camera | trials | spheres | frames | focus hidden [%] | collisions "
               "[frames] | jumps [frames] | min clearance | searches | replan wall median / p99 "
               "[ms] | replan CPU median / p99 [ms] | follow per frame, CPU [ms] (main thread) | "
               "occluder update per occluder, CPU [ms] |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : table.rows) {
    const auto [wallMedian, wallP99] = latency(r.plans);
    const auto [cpuMedian, cpuP99] = latency(r.plans, true);
    std::cout << "| " << r.scenario << " | " << r.camera << " | " << r.trials << " | " << r.spheres
              << " | " << r.total.frames << " | " << fixed(100.0 * r.total.occludedShare(), 1)
              << " | " << r.total.collisions << " | " << r.total.jumps << " | "
              << fixed(r.total.minClearance, 3) << " | ";
    if (r.planner)
      std::cout << r.plans.size() << " | " << fixed(wallMedian, 2) << " / " << fixed(wallP99, 2)
                << " | " << fixed(cpuMedian, 2) << " / " << fixed(cpuP99, 2) << " | ";
    else
      std::cout << "– | – | – | ";
    if (r.follow)
      std::cout << fixed(r.followMs / r.trials, 3) << " (" << fixed(r.followMainMs / r.trials, 3)
                << ") | – |\n";
    else if (r.planner)
      std::cout << "– | " << fixed(r.occluderMs, 4) << " |\n";
    else
      std::cout << "– | – |\n";
  }

  // The must-check rows of the issue, from the rows above.
  bool collisionsOk = true, occluderOk = true, followOk = true, hiddenOk = true,
       hiddenTeleport = true;
  double worstOccluder = 0.0, worstFollow = 0.0;
  int planned = 0;
  std::string followWhere = "no roadmap of 1500–2500 spheres was run";
  for (const Row& r : table.rows) {
    if (r.planner) {
      collisionsOk = collisionsOk && r.total.collisions == 0;
      ++planned;
    }
    if (r.planner && !r.follow) {
      worstOccluder = std::max(worstOccluder, r.occluderMs);
      occluderOk = occluderOk && r.occluderMs <= 0.5;
    }
    if (r.follow && r.spheres >= 1500 && r.spheres <= 2500) {
      worstFollow = std::max(worstFollow, r.followMs / r.trials);
      followOk = followOk && r.followMs / r.trials <= 2.0;
      followWhere = "worst " + fixed(worstFollow, 3) + " ms";
    }
  }
  for (const Row& r : table.rows)
    if (r.follow)
      for (const Row& other : table.rows) {
        if (other.scenario != r.scenario || other.planner) continue;
        if (other.camera == "ray-cast camera, speed-limited")
          hiddenOk = hiddenOk && r.total.occludedShare() < other.total.occludedShare();
        if (other.camera == "ray-cast camera")
          hiddenTeleport = hiddenTeleport && r.total.occludedShare() < other.total.occludedShare();
      }
  const auto yes = [](bool ok) { return ok ? "yes" : "no"; };
  std::cout << "\n| must | met | figure |\n|---|---|---|\n"
            << "| follow camera ≤ 2 ms per frame (CPU: local model + planning thread) on a "
               "≈ 2000-sphere roadmap | "
            << (followWhere.rfind("worst", 0) == 0 ? yes(followOk) : "not run") << " | "
            << followWhere << " |\n"
            << "| incremental occluder update ≤ 0.5 ms per occluder per frame | " << yes(occluderOk)
            << " | worst " << fixed(worstOccluder, 4) << " ms |\n"
            << "| zero collisions (planner-driven cameras, " << planned << " rows) | "
            << yes(collisionsOk) << " | see the collisions column |\n"
            << "| follow camera hidden less than the ray-cast camera held to its speed, every dash "
               "scenario | "
            << yes(hiddenOk) << " | per-frame line of sight |\n"
            << "| … and less than the teleporting ray-cast camera | " << yes(hiddenTeleport)
            << " | it sits on the line of sight by construction and pays with jumps |\n";
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("bench_dynamic", [&] {
    const std::optional<Options> parsed = parse(argc, argv);
    if (!parsed) return 0;
    const Options& o = *parsed;
    Table table;
    if (o.hall) runHalls(table, o);
    for (const std::string& scene : camctl::bench::expandScenes(o.scenes))
      runScene(table, scene, o);
    print(table, o.maps);
    return 0;
  });
}
