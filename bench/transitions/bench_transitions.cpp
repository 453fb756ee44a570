// bench_transitions — thesis ch. 3 Table 1, run-time rows ("Avg. Path Length [# nodes]",
// "Avg. Search [ms]", "Avg. Post-processing [ms]"), and the quality of the transitions,
// over random start/end/focus triples per scene, for four cameras in one run:
//   planner   — this kit: A* with eq. 1, occlusion-map refinement (CPU ray casting),
//               shrinking and Hermite smoothing (§2.2–2.3);
//   shortest  — the same pipeline with α = 0 (plain shortest path, no refinement);
//   straight  — straight-line interpolation from start to end;
//   jump      — a ray-cast "jump" camera: on the straight line, but whenever the focus is
//               occluded it jumps in front of the occluder on the line of sight (§4.2).
// Per camera: the share of the transition (by arc length, i.e. time at constant speed) with
// the focus visible (exact Bullet ray camera → focus), the share of transitions that
// collide (a sample closer to the geometry than the camera radius, or a step through it),
// path length, maximum curvature (discrete, on 1/200 samples of the path), and the largest
// jump between consecutive samples relative to the sample spacing.
//
//   bench_transitions SCENE... [--spheres N | --dx X] [--triples N] [--seed S]
//                     [--cache DIR] [--map-size N] [--threads T]
#include <osg/Notify>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "../common/BenchFormat.h"
#include "../common/BenchScenes.h"
#include "../common/SceneBenchOptions.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "camctl/planning/RoadmapBudget.h"
#include "camctl/planning/RoadmapFile.h"
#include "camctl/planning/TransitionPlanner.h"
#include "camctl/planning/ViewpointFinder.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "common/ValueParsers.h"
#include "osgCamCtl/TransitionManipulator.h"

namespace fs = std::filesystem;
using Eigen::Vector3f;

namespace {

struct Options : camctl::bench::SceneBenchOptions {
  Options() : SceneBenchOptions(3000, 7) {}
  float dx = 0.0f;
  int triples = 100;
  int mapSize = 32;
  unsigned threads = 0;
  camctl::VisibilityStorage storage = camctl::VisibilityStorage::Auto;
  float cluster = 0.0f;  // cluster side in Δx; 0: the settings' default
};

// Returns nullopt for --help (printed).
std::optional<Options> parse(int argc, char** argv) {
  using namespace camctl::cli;
  Options o;
  CliApp app("bench_transitions",
             "Thesis ch. 3 Table 1 (search and post-processing rows) and the quality of planned "
             "transitions against shortest paths, straight lines and a ray-cast jump camera.");
  o.define(app, "scenes to plan in (needed)");
  CliApp::addValue(app, "--dx", CliApp::number(o.dx, 1e-4, 1e6), "roadmap Δx instead of --spheres")
      ->type_name("X");
  CliApp::addValue(
      app, "--visibility",
      [&o](const std::string& option, const std::string& text) {
        const std::string_view kind = parseChoice(option, text, {"per-pair", "clustered", "auto"});
        o.storage = kind == "per-pair"    ? camctl::VisibilityStorage::PerPair
                    : kind == "clustered" ? camctl::VisibilityStorage::Clustered
                                          : camctl::VisibilityStorage::Auto;
      },
      "the roadmaps' visibility table, as camctl-roadmap build (default auto)")
      ->type_name("per-pair|clustered|auto");
  CliApp::addValue(app, "--cluster", CliApp::number(o.cluster, 1e-3, 1e6),
                   "clustered table: cluster side in Δx (default 6)")
      ->type_name("K");
  CliApp::addValue(app, "--triples", CliApp::integer(o.triples, 1, 100000),
                   "start/end/focus triples, 1..100000 (default 100)")
      ->type_name("N");
  CliApp::addValue(app, "--map-size", CliApp::integer(o.mapSize, 4, 1024),
                   "occlusion map side, 4..1024 (default 32)")
      ->type_name("N");
  CliApp::addValue(app, "--threads", CliApp::integer(o.threads, 0, 1024),
                   "roadmap build threads (default 0: all cores)")
      ->type_name("T");
  if (!app.parseOrPrintHelp(argc, argv)) return std::nullopt;
  if (o.scenes.empty()) throw camctl::Error("no scene given (bench_transitions SCENE...)");
  return o;
}

// One camera's trajectory, sampled evenly by arc length (or, for the jump camera, by the
// parameter of its straight line).
using Samples = std::vector<Vector3f>;

struct Quality {
  double visible = 0, length = 0, curvature = 0, jump = 0;
  bool collided = false;
};

Quality measure(const camctl::CollisionScene& scene, const camctl::CollisionScene& occluders,
                const Samples& s, const Vector3f& focus, float cameraRadius, float spacing) {
  Quality q;
  int visible = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    visible += !occluders.anyHit(s[i], focus);
    if (scene.distance(s[i], cameraRadius) < cameraRadius * 0.999f) q.collided = true;
    if (i == 0) continue;
    const float step = (s[i] - s[i - 1]).norm();
    q.length += step;
    q.jump = std::max<double>(q.jump, step / spacing);
    if (step > 0 && scene.anyHit(s[i - 1], s[i])) q.collided = true;
    if (i + 1 < s.size()) {
      const Vector3f a = s[i] - s[i - 1], b = s[i + 1] - s[i];
      if (a.norm() > 1e-6f && b.norm() > 1e-6f) {
        const double angle =
            std::acos(std::clamp<double>(a.normalized().dot(b.normalized()), -1, 1));
        q.curvature = std::max(q.curvature, angle / (0.5 * (a.norm() + b.norm())));
      }
    }
  }
  q.visible = s.empty() ? 0.0 : static_cast<double>(visible) / s.size();
  return q;
}

Samples samplePath(const camctl::TransitionPath& path, int count) {
  Samples s;
  for (int i = 0; i <= count; ++i) s.push_back(path.position(path.length() * i / count));
  return s;
}

Samples straight(const Vector3f& a, const Vector3f& b, int count) {
  Samples s;
  for (int i = 0; i <= count; ++i) s.push_back(a + (b - a) * (static_cast<float>(i) / count));
  return s;
}

// On the straight line, but pulled in front of the first occluder seen from the focus.
Samples jumpCamera(const camctl::CollisionScene& scene, const Vector3f& a, const Vector3f& b,
                   const Vector3f& focus, float cameraRadius, int count) {
  Samples s = straight(a, b, count);
  for (Vector3f& p : s) {
    const camctl::RayHit hit = scene.closestHit(focus, p);
    if (!hit.hit) continue;
    const Vector3f toCamera = p - focus;
    const float distance = toCamera.norm() * hit.fraction - cameraRadius;
    p = focus + toCamera.normalized() * std::max(0.0f, distance);
  }
  return s;
}

struct Totals {
  double visible = 0, collided = 0, length = 0, curvature = 0, jump = 0;
  void add(const Quality& q) {
    visible += q.visible, collided += q.collided, length += q.length;
    curvature = std::max(curvature, q.curvature), jump = std::max(jump, q.jump);
  }
};

struct Row {
  std::string scene;
  std::size_t polygons = 0, spheres = 0, nodes = 0, reachable = 0;
  int triples = 0, partial = 0, snapped = 0;
  double pathNodes = 0, searchMs = 0, postMs = 0, maps = 0;
  double searchCpuMs = 0, postCpuMs = 0, mapMs = 0, probeMs = 0, pixelSearchMs = 0,
         pixelSearches = 0, straightStretches = 0;
  std::vector<double> searchTimes, postTimes, postCpuTimes;
  std::map<std::string, Totals> cameras;
  // Pick → transition start (TransitionManipulator::inspect): viewpoint search + plan.
  std::vector<double> pickTimes, pickSearchTimes;
  int picks = 0, pickFailures = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::shared_ptr<const camctl::Roadmap> roadmapFor(const std::string& path,
                                                  const camctl::bench::PlanningScene& scene,
                                                  const Options& o) {
  static const char* const kinds[] = {"", "-clustered", "-auto"};
  const std::string key = (o.dx > 0 ? "dx" + std::to_string(o.dx) : std::to_string(o.spheres)) +
                          kinds[static_cast<int>(o.storage)] +
                          (o.cluster > 0 ? "-k" + std::to_string(o.cluster) : std::string());
  return camctl::bench::cachedRoadmap(
      path, scene, o.cache, key,
      [&] {
        camctl::RoadmapSettings settings = camctl::bench::sceneSettings(scene);
        settings.threads = o.threads;
        settings.visibilityStorage = o.storage;
        if (o.cluster > 0) settings.clusterCells = o.cluster;
        settings.cellSize =
            o.dx > 0 ? o.dx
                     : camctl::RoadmapBudget::cellSize(*scene.collision, settings, o.spheres);
        return settings;
      },
      "bench_transitions");
}

// A click from `eye` along `direction`: the surface point hit (if any) is inspected as
// TransitionManipulator::inspect does — a free viewpoint that sees it at the default pick
// distance (camctl::ViewpointFinder), then the plan there; timed from the hit to the plan.
void measurePick(Row& row, const camctl::CollisionScene& scene,
                 const camctl::TransitionPlanner& planner, const Vector3f& eye,
                 const Vector3f& direction) {
  const camctl::RayHit hit = scene.closestHit(eye, eye + direction.normalized() * 1000.0f);
  if (!hit.hit) return;
  const auto begin = std::chrono::steady_clock::now();
  const camctl::ViewpointFinder finder(planner.coarsePlanner(), &scene);
  camctl::ViewpointSettings settings;
  settings.distance = static_cast<float>(osgCamCtl::TransitionManipulator::kDefaultPickDistance);
  const std::optional<camctl::Viewpoint> viewpoint = finder.find(hit.point, eye, settings);
  const std::chrono::duration<double, std::milli> search = std::chrono::steady_clock::now() - begin;
  if (viewpoint) planner.plan({eye, viewpoint->eye, hit.point});
  const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - begin;
  ++row.picks;
  row.pickFailures += !viewpoint;
  if (viewpoint) row.pickTimes.push_back(took.count());
  if (viewpoint) row.pickSearchTimes.push_back(search.count());
}

// Collisions are measured against the collision scene, the focus's visibility against the
// occluders (a level's opaque faces: a clip brush blocks the camera, not the view).
Row run(const std::string& path, const Options& o) {
  const camctl::bench::PlanningScene planning = camctl::bench::loadPlanningScene(path);
  const camctl::CollisionScene& scene = *planning.collision;
  const camctl::CollisionScene& occluders = planning.occluderScene();
  const auto roadmap = roadmapFor(path, planning, o);
  camctl::RoadmapSettings gridSettings = roadmap->info().settings;
  const camctl::OccupancyGrid grid =
      camctl::RoadmapBuilder(scene, gridSettings, &occluders).visibilityGrid();
  camctl::RayCastOcclusionMapSource maps(occluders, &grid);

  const float cell = roadmap->info().settings.cellSize;
  camctl::PlannerSettings settings;
  settings.cameraRadius = 0.1f * cell;
  settings.occlusionMapSize = o.mapSize;
  const camctl::TransitionPlanner planner(roadmap, settings, &maps);
  camctl::PlannerSettings plain = settings;
  plain.alpha = 0.0f;
  plain.refine = false;
  const camctl::TransitionPlanner shortest(roadmap, plain, nullptr);

  Row row;
  row.scene = fs::path(path).stem().string();
  row.polygons = scene.triangles().triangleCount();
  row.spheres = roadmap->sphereCount();
  row.nodes = roadmap->nodeCount();

  // Random free points: inside usable free spheres of the largest connected part of the
  // free space (closed solids and the void around sealed levels get spheres too, ch. 3
  // §2.1, which no transition can reach), uniformly over its spheres.
  camctl::bench::FreePoints randomPoint(
      planner.coarsePlanner(), camctl::bench::largestComponent(planner.coarsePlanner()), o.seed);
  const int count = 200;
  row.reachable = randomPoint.sphereCount();
  for (int t = 0; t < o.triples; ++t) {
    const Vector3f start = randomPoint(), end = randomPoint(), focus = randomPoint();
    const camctl::TransitionPlan plan = planner.plan({start, end, focus});
    const camctl::TransitionPlan base = shortest.plan({start, end, focus});
    ++row.triples;
    row.partial += plan.status == camctl::PlanStatus::Partial;
    row.snapped += !plan.warnings.empty();
    row.pathNodes += static_cast<double>(plan.coarse.points.size());
    row.searchTimes.push_back(plan.searchMs);
    row.postTimes.push_back(plan.postProcessingMs);
    row.searchMs += plan.searchMs;
    row.postMs += plan.postProcessingMs;
    row.maps += static_cast<double>(plan.refinement.occlusionMaps);
    row.searchCpuMs += plan.searchCpuMs;
    row.postCpuMs += plan.postProcessingCpuMs;
    row.postCpuTimes.push_back(plan.postProcessingCpuMs);
    row.mapMs += plan.refinement.mapMs;
    row.probeMs += plan.refinement.probeMs;
    row.pixelSearchMs += plan.refinement.searchMs;
    row.pixelSearches += static_cast<double>(plan.refinement.mapSearches);
    row.straightStretches += static_cast<double>(plan.refinement.straightStretches);
    const float radius = settings.cameraRadius;
    row.cameras["planner"].add(measure(scene, occluders, samplePath(plan.path, count), focus,
                                       radius, plan.path.length() / count));
    row.cameras["shortest"].add(measure(scene, occluders, samplePath(base.path, count), focus,
                                        radius, base.path.length() / count));
    row.cameras["straight"].add(measure(scene, occluders, straight(start, end, count), focus,
                                        radius, (end - start).norm() / count));
    row.cameras["jump"].add(measure(scene, occluders,
                                    jumpCamera(occluders, start, end, focus, radius, count), focus,
                                    radius, (end - start).norm() / count));
    measurePick(row, occluders, planner, start, randomPoint() - start);
  }
  return row;
}

using camctl::bench::fixed;

void print(const std::vector<Row>& rows) {
  auto header = [&](const char* first) {
    std::cout << "| " << first;
    for (const Row& r : rows) std::cout << " | " << r.scene;
    std::cout << " |\n|---";
    for (std::size_t i = 0; i < rows.size(); ++i) std::cout << "|---";
    std::cout << "|\n";
  };
  auto line = [&](const std::string& name, auto value) {
    std::cout << "| " << name;
    for (const Row& r : rows) std::cout << " | " << value(r);
    std::cout << " |\n";
  };
  std::cout << "### Run-time planning, ch. 3 Table 1 rows (single thread)\n\n";
  header("Environment");
  line("Polygons", [](const Row& r) { return std::to_string(r.polygons); });
  line("Spheres", [](const Row& r) { return std::to_string(r.spheres); });
  line("Spheres in the largest free part",
       [](const Row& r) { return std::to_string(r.reachable); });
  line("Roadmap nodes", [](const Row& r) { return std::to_string(r.nodes); });
  line("Transitions (partial, snapped)", [](const Row& r) {
    return std::to_string(r.triples) + " (" + std::to_string(r.partial) + ", " +
           std::to_string(r.snapped) + ")";
  });
  line("Avg. Path Length [# nodes]",
       [](const Row& r) { return fixed(r.pathNodes / r.triples, 1); });
  line("Avg. Search [ms]", [](const Row& r) { return fixed(r.searchMs / r.triples, 2); });
  line("Median Search [ms]", [](const Row& r) { return fixed(median(r.searchTimes), 2); });
  line("Avg. Post-processing [ms]", [](const Row& r) { return fixed(r.postMs / r.triples, 2); });
  line("Median Post-processing [ms]", [](const Row& r) { return fixed(median(r.postTimes), 2); });
  line("Avg. occlusion maps", [](const Row& r) { return fixed(r.maps / r.triples, 1); });
  // The same stages in CPU time of the planning thread: on a loaded machine the wall clock
  // also counts the time the thread waits for a core.
  line("Avg. Search, thread CPU [ms]",
       [](const Row& r) { return fixed(r.searchCpuMs / r.triples, 2); });
  line("Avg. Post-processing, thread CPU [ms]",
       [](const Row& r) { return fixed(r.postCpuMs / r.triples, 2); });
  line("Median Post-processing, thread CPU [ms]",
       [](const Row& r) { return fixed(median(r.postCpuTimes), 2); });
  line("· of which occlusion maps [ms]",
       [](const Row& r) { return fixed(r.mapMs / r.triples, 2); });
  line("· of which straight-line pixel probes [ms]",
       [](const Row& r) { return fixed(r.probeMs / r.triples, 2); });
  line("· of which pixel A* [ms]",
       [](const Row& r) { return fixed(r.pixelSearchMs / r.triples, 2); });
  line("Avg. pixel A* runs", [](const Row& r) { return fixed(r.pixelSearches / r.triples, 1); });
  line("Avg. stretches kept straight (visible line)",
       [](const Row& r) { return fixed(r.straightStretches / r.triples, 1); });
  line("Must: avg. post-processing ≤ 2 ms (wall, thread CPU)", [](const Row& r) {
    return std::string(r.postMs / r.triples <= 2.0 ? "yes" : "no")
        .append(", ")
        .append(r.postCpuMs / r.triples <= 2.0 ? "yes" : "no");
  });
  std::cout << "\nThesis (GTX 580 era PC): search 1.8–27.7 ms, post-processing 0.41–6.61 ms "
               "(Town: 14.48 / 0.63 ms for 14.7 nodes).\n\n";

  std::cout
      << "### Pick → transition start (viewpoint search + plan, one click per transition)\n\n";
  header("Environment");
  line("Clicks on a surface (no free viewpoint)", [](const Row& r) {
    return std::to_string(r.picks) + " (" + std::to_string(r.pickFailures) + ")";
  });
  line("Median [ms]", [](const Row& r) { return fixed(median(r.pickTimes), 2); });
  line("· of which the viewpoint search, median [ms]",
       [](const Row& r) { return fixed(median(r.pickSearchTimes), 2); });
  line("Max [ms]", [](const Row& r) {
    return fixed(
        r.pickTimes.empty() ? 0.0 : *std::max_element(r.pickTimes.begin(), r.pickTimes.end()), 2);
  });
  line("Must: max ≤ 50 ms", [](const Row& r) {
    return std::string(!r.pickTimes.empty() &&
                               *std::max_element(r.pickTimes.begin(), r.pickTimes.end()) <= 50.0
                           ? "yes"
                           : "no");
  });
  std::cout << "\n";

  std::cout << "### Transition quality per camera (mean over transitions; curvature and jump: "
               "max)\n\n";
  header("Camera · metric");
  for (const char* camera : {"planner", "shortest", "straight", "jump"}) {
    const std::string c = camera;
    line(c + " · focus visible [%]",
         [&](const Row& r) { return fixed(100.0 * r.cameras.at(c).visible / r.triples, 1); });
    line(c + " · colliding [%]",
         [&](const Row& r) { return fixed(100.0 * r.cameras.at(c).collided / r.triples, 1); });
    line(c + " · length",
         [&](const Row& r) { return fixed(r.cameras.at(c).length / r.triples, 2); });
    line(c + " · max curvature [1/unit]",
         [&](const Row& r) { return fixed(r.cameras.at(c).curvature, 2); });
    line(c + " · max jump [× step]", [&](const Row& r) { return fixed(r.cameras.at(c).jump, 1); });
  }
  // Issue #18's Musts on real levels: the planner never collides and keeps the focus in view
  // longer than the shortest path.
  line("Must: planner 0 collisions, focus visible above shortest", [](const Row& r) {
    const Totals& p = r.cameras.at("planner");
    return std::string(p.collided == 0 && p.visible > r.cameras.at("shortest").visible ? "yes"
                                                                                       : "no");
  });
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("bench_transitions", [&] {
    osg::setNotifyLevel(osg::WARN);
    const std::optional<Options> parsed = parse(argc, argv);
    if (!parsed) return 0;
    const Options& o = *parsed;
    std::vector<Row> rows;
    for (const std::string& path : camctl::bench::expandScenes(o.scenes)) {
      std::cerr << "bench_transitions: " << path << " ...\n";
      rows.push_back(run(path, o));
    }
    print(rows);
    return 0;
  });
}
