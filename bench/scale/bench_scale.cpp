// bench_scale — issue #18 part 5: thesis ch. 3 Table 1 against the sphere count on real
// levels. For each scene (the largest OpenArena maps by brush count) and each sphere budget
// (default 3000, 10000, 30000) the seeded roadmap on the level's own geometry
// (BenchScenes.h) at a visibility distance (default 25 %):
//   - precomputation: sphere placement and seed fill / visibility table (wall seconds, as the
//     builder measures them) and the process CPU seconds of the build, which a loaded machine
//     inflates less; the Δx search of camctl::RoadmapBudget is reported apart;
//   - memory: Roadmap::memoryBytes (MB, MB per 1000 spheres) and the process's resident set
//     after the build and its peak so far (VmRSS / VmHWM; the budgets run in increasing
//     order, so the peak is the largest build's);
//   - visibility pairs within the distance, non-zero pairs stored;
//   - the roadmap's visibility table as the product builds it (RoadmapBuilder, what
//     `camctl-roadmap build --visibility KIND --cluster K` does; --visibility, default auto:
//     the clustered table from RoadmapSettings::clusteredFrom spheres on) and its accuracy:
//     mean |p − p_ref| against a 1024-ray reference on random pairs within the distance
//     (VisibilityReference.h); for a per-pair roadmap with --cluster K also the clustered
//     table (camctl::ClusteredVisibilityTable, clusters K·Δx wide) on the same spheres: its
//     time, rays, memory and accuracy on the same pairs;
//   - run time (Table 1's rows): mean and median A* search and post-processing (occlusion-map
//     refinement, shrinking, smoothing) over random start/end/focus triples, one thread, as
//     bench_transitions plans them.
// Prints a markdown table and writes the rows as a gnuplot data file (--dat; plot with
// bench/scale/scale.gp).
//
//   bench_scale SCENE... [--spheres N,N,...] [--vis-distance F] [--triples T] [--cache DIR]
//               [--threads T] [--dat FILE] [--cluster K] [--reference-pairs P]
//               [--visibility per-pair|clustered|auto] [--budget-passes P]
#include <osg/Notify>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../common/BenchFormat.h"
#include "../common/BenchScenes.h"
#include "../common/VisibilityReference.h"
#include "camctl/geometry/ParallelFor.h"
#include "camctl/planning/ClusteredVisibilityTable.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "camctl/planning/RoadmapBudget.h"
#include "camctl/planning/TransitionPlanner.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "common/ValueParsers.h"

namespace fs = std::filesystem;

namespace {

struct Options {
  std::vector<std::string> scenes;
  std::vector<std::size_t> budgets{3000, 10000, 30000};
  float visibilityDistance = 0.25f;
  int triples = 50;
  float cluster = 0.0f;  // cluster side in Δx; 0: the settings' default, no extra table
  camctl::VisibilityStorage storage = camctl::VisibilityStorage::Auto;
  int budgetPasses = camctl::RoadmapBudget::kDefaultPasses;
  std::size_t referencePairs = 300;
  std::string cache, dat;
  unsigned threads = 0;
};

std::optional<Options> parse(int argc, char** argv) {
  using camctl::cli::CliApp;
  Options o;
  CliApp app("bench_scale",
             "Roadmap precomputation, memory and planning time against the sphere count.");
  app.add_option("SCENE", o.scenes, "scenes (openarena:NAME, .bsp, .osgt, ...; needed)");
  CliApp::addValue(
      app, "--spheres",
      [&o](const std::string& option, const std::string& text) {
        o.budgets.clear();
        std::stringstream list(text);
        for (std::string item; std::getline(list, item, ',');)
          o.budgets.push_back(
              static_cast<std::size_t>(camctl::cli::parseInteger(option, item, 10, 1000000)));
        std::sort(o.budgets.begin(), o.budgets.end());
      },
      "sphere budgets, comma-separated (default 3000,10000,30000)")
      ->type_name("N,N,...");
  CliApp::addValue(app, "--vis-distance", CliApp::number(o.visibilityDistance, 0.0, 1.0),
                   "visibility distance, share of the region's diagonal (default 0.25)")
      ->type_name("F");
  CliApp::addValue(app, "--triples", CliApp::integer(o.triples, 1, 100000),
                   "start/end/focus triples per roadmap (default 50)")
      ->type_name("N");
  CliApp::addValue(app, "--cluster", CliApp::number(o.cluster, 0.0, 1e6),
                   "also compute the clustered visibility table, clusters K·Δx wide (0: no)")
      ->type_name("K");
  CliApp::addValue(
      app, "--visibility",
      [&o](const std::string& option, const std::string& text) {
        const std::string_view kind =
            camctl::cli::parseChoice(option, text, {"per-pair", "clustered", "auto"});
        o.storage = kind == "per-pair"    ? camctl::VisibilityStorage::PerPair
                    : kind == "clustered" ? camctl::VisibilityStorage::Clustered
                                          : camctl::VisibilityStorage::Auto;
      },
      "the roadmap's visibility table, as camctl-roadmap build (default auto)")
      ->type_name("per-pair|clustered|auto");
  CliApp::addValue(app, "--budget-passes", CliApp::integer(o.budgetPasses, 0, 100),
                   "sphere placements of the Δx search (default 10, RoadmapBudget's)")
      ->type_name("P");
  CliApp::addValue(app, "--reference-pairs", CliApp::integer(o.referencePairs, 0, 1000000),
                   "pairs checked against the 1024-ray reference (default 300)")
      ->type_name("P");
  CliApp::addText(app, "--cache", o.cache, "roadmap cache folder")->type_name("DIR");
  CliApp::addText(app, "--dat", o.dat, "write the rows as a gnuplot data file")->type_name("FILE");
  CliApp::addValue(app, "--threads", CliApp::integer(o.threads, 0, 4096),
                   "roadmap build threads (default 0: all)")
      ->type_name("T");
  if (!app.parseOrPrintHelp(argc, argv)) return std::nullopt;
  if (o.scenes.empty()) throw camctl::Error("no scene given (bench_scale SCENE...)");
  return o;
}

struct Row {
  std::string scene;
  std::size_t budget = 0, spheres = 0, nodes = 0;
  float dx = 0.0f;
  double budgetSeconds = 0.0, budgetCpuSeconds = 0.0, sphereSeconds = 0.0, visibilitySeconds = 0.0;
  double buildCpuSeconds = 0.0;  // process CPU of the build (0: read from the cache)
  double memoryMB = 0.0, rssMB = 0.0, peakMB = 0.0;
  std::uint64_t pairs = 0, nonZero = 0;
  std::string table = "per-pair";  // the roadmap's visibility table
  double tableMB = 0.0;
  // The clustered table (--cluster) on the same spheres, and both tables' accuracy.
  double clusterSeconds = 0.0, clusterCpuSeconds = 0.0, clusterMB = 0.0;
  std::uint32_t clusters = 0;
  std::uint64_t clusterRays = 0, rays = 0;
  double tableError = 0.0, clusterError = 0.0;
  std::size_t referencePairs = 0;
  double searchMs = 0.0, searchMedianMs = 0.0, postMs = 0.0, postMedianMs = 0.0, pathNodes = 0.0;
  double expandedNodes = 0.0;  // A* nodes closed per search, mean
  // The corridor search (PlannerSettings::corridorFrom) against the exact one on the same
  // triples: the exact search's CPU time and the corridor path's cost over the exact.
  bool corridor = false;
  double exactCpuMs = 0.0, excessMean = 0.0, excessMax = 0.0;  // excess in %
  double searchCpuMs = 0.0, postCpuMs = 0.0;  // the planning thread's CPU time, mean
};

// A "VmRSS:"-style line of /proc/self/status in MB (0 where there is none).
double procStatusMB(const std::string& field) {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind(field, 0) == 0) return std::stod(line.substr(field.size())) / 1024.0;
  return 0.0;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Row measure(const std::string& path, const camctl::bench::PlanningScene& planning,
            std::size_t budget, const Options& o) {
  Row row;
  row.scene = fs::path(path).stem().string();
  row.budget = budget;
  camctl::RoadmapSettings base = camctl::bench::sceneSettings(planning);
  base.threads = o.threads;
  base.visibilityDistance = o.visibilityDistance;
  base.visibilityStorage = o.storage;
  if (o.cluster > 0.0f) base.clusterCells = o.cluster;
  // The kind the budget will give (the threshold applies to the budget; RoadmapBuilder
  // applies it to the spheres placed) names the cache file.
  const bool clusteredKey = base.storageFor(budget) == camctl::VisibilityStorage::Clustered;
  const std::string key =
      std::to_string(budget) + "-vis" + std::to_string(o.visibilityDistance) +
      (clusteredKey ? "-clustered" + std::to_string(base.clusterCells) : std::string()) + "-p" +
      std::to_string(o.budgetPasses);
  std::clock_t buildCpu = 0;
  const auto roadmap = camctl::bench::cachedRoadmap(
      path, planning, o.cache, key,
      [&] {
        camctl::RoadmapSettings settings = base;
        const auto start = std::chrono::steady_clock::now();
        const std::clock_t cpu = std::clock();
        settings.cellSize =
            camctl::RoadmapBudget::choose(*planning.collision, settings, budget, o.budgetPasses)
                .cellSize;
        row.budgetSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        row.budgetCpuSeconds = static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
        std::cerr << "bench_scale: " << row.scene << ", " << budget << " spheres: Δx "
                  << settings.cellSize << " (" << row.budgetSeconds << " s), building ...\n";
        buildCpu = std::clock();
        return settings;
      },
      "bench_scale");
  if (buildCpu != 0)
    row.buildCpuSeconds = static_cast<double>(std::clock() - buildCpu) / CLOCKS_PER_SEC;
  row.rssMB = procStatusMB("VmRSS:");
  row.peakMB = procStatusMB("VmHWM:");
  const camctl::RoadmapBuildInfo& info = roadmap->info();
  row.dx = info.settings.cellSize;
  row.spheres = roadmap->sphereCount();
  row.nodes = roadmap->nodeCount();
  row.sphereSeconds = info.sphereSeconds;
  row.visibilitySeconds = info.visibilitySeconds;
  row.memoryMB = static_cast<double>(roadmap->memoryBytes()) / (1024.0 * 1024.0);
  row.pairs = info.visibilityPairs;
  row.nonZero = roadmap->visibility().nonZeroPairs();
  row.rays = info.rays;
  if (const auto* clustered = roadmap->visibility().clustered()) {
    row.table = "clustered";
    row.clusters = clustered->clusterCount();
  }
  row.tableMB = static_cast<double>(roadmap->visibility().memoryBytes()) / (1024.0 * 1024.0);

  // Planning as bench_transitions does it: occlusion maps ray cast against the occluders.
  const camctl::CollisionScene& occluders = planning.occluderScene();
  const camctl::OccupancyGrid grid =
      camctl::RoadmapBuilder(*planning.collision, info.settings, &occluders).visibilityGrid();
  camctl::RayCastOcclusionMapSource maps(occluders, &grid);
  std::mt19937_64 random(0xACC0ACC0ull);
  const auto reference = camctl::bench::VisibilityReference::compute(
      *roadmap, occluders, grid, o.referencePairs, 1024, info.settings.seed, o.threads, random);
  row.referencePairs = reference.pairs.size();
  row.tableError = reference.error(roadmap->visibility()).mean;
  if (o.cluster > 0.0f && roadmap->visibility().perPair()) {
    camctl::VisibilityOptions options;
    options.rays = info.settings.visibilityRays;
    options.earlyOutRays = info.settings.earlyOutRays;
    options.maxDistance = info.visibilityDistance;
    options.seed = info.settings.seed;
    options.threads = o.threads;
    camctl::VisibilityStatistics statistics;
    const std::clock_t cpu = std::clock();
    const auto table = camctl::ClusteredVisibilityTable::compute(
        roadmap->spheres(), occluders, &grid, options, o.cluster * row.dx, &statistics);
    row.clusterCpuSeconds = static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
    row.clusterSeconds = statistics.seconds;
    row.clusterRays = statistics.rays;
    row.clusters = table.clusterCount();
    row.clusterMB = static_cast<double>(table.memoryBytes()) / (1024.0 * 1024.0);
    row.clusterError = reference.error(table).mean;
  }
  camctl::PlannerSettings settings;
  settings.cameraRadius = 0.1f * row.dx;
  const camctl::TransitionPlanner planner(roadmap, settings, &maps);
  camctl::bench::FreePoints randomPoint(
      planner.coarsePlanner(), camctl::bench::largestComponent(planner.coarsePlanner()), 7);
  camctl::PlannerSettings exactSettings = settings;
  exactSettings.corridorFrom = 0;
  row.corridor = roadmap->nodeCount() >= settings.corridorFrom;
  std::optional<camctl::CoarsePlanner> exact;
  if (row.corridor) exact.emplace(roadmap, exactSettings);
  std::vector<double> search, post;
  for (int t = 0; t < o.triples; ++t) {
    const camctl::TransitionRequest request{randomPoint(), randomPoint(), randomPoint()};
    const camctl::TransitionPlan plan = planner.plan(request);
    if (exact) {
      const std::clock_t cpu = std::clock();
      const camctl::CoarsePath best =
          exact->search(exact->locate(request.start, "start"), exact->locate(request.end, "end"),
                        exact->focusSphere(request.focus));
      row.exactCpuMs +=
          1000.0 * static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC / o.triples;
      const double excess = 100.0 * (plan.coarse.cost / best.cost - 1.0);
      row.excessMean += excess / o.triples;
      row.excessMax = std::max(row.excessMax, excess);
    }
    search.push_back(plan.searchMs);
    post.push_back(plan.postProcessingMs);
    row.pathNodes += static_cast<double>(plan.coarse.points.size()) / o.triples;
    row.expandedNodes += static_cast<double>(plan.coarse.expandedNodes) / o.triples;
    row.searchCpuMs += plan.searchCpuMs / o.triples;
    row.postCpuMs += plan.postProcessingCpuMs / o.triples;
  }
  for (std::size_t k = 0; k < search.size(); ++k) {
    row.searchMs += search[k] / o.triples;
    row.postMs += post[k] / o.triples;
  }
  row.searchMedianMs = median(search);
  row.postMedianMs = median(post);
  return row;
}

using camctl::bench::fixed;

void printVisibility(const std::vector<Row>& rows, const Options& o) {
  std::cout << "\n| Scene | Spheres | Rays | Mean abs(p - p_ref), the roadmap's table | Clustered "
               "table on a per-pair roadmap ("
            << o.cluster << "·Δx): clusters | … time [s] (CPU) | … rays | … memory [MB] | … MB "
            << "/ 1000 spheres | … mean abs(p - p_ref) |\n"
            << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows)
    std::cout << "| " << r.scene << " | " << r.spheres << " | " << r.rays << " | "
              << fixed(r.tableError, 4) << " (" << r.referencePairs << " pairs) | " << r.clusters
              << " | " << fixed(r.clusterSeconds, 1) << " (" << fixed(r.clusterCpuSeconds, 1)
              << ") | " << r.clusterRays << " | " << fixed(r.clusterMB, 1) << " | "
              << fixed(1000.0 * r.clusterMB / std::max<std::size_t>(1, r.spheres), 2) << " | "
              << fixed(r.clusterError, 4) << " |\n";
}

void print(const std::vector<Row>& rows, const Options& o) {
  std::cout
      << "\n### Roadmap scale (" << fixed(100.0 * o.visibilityDistance, 0)
      << " % visibility distance, " << camctl::resolveThreadCount(o.threads)
      << " build threads, planning on one thread, " << o.triples << " triples)\n\n"
      << "| Scene | Budget | Spheres | Δx | Nodes | Table (clusters) | Table [MB] | Mean abs(p - "
         "p_ref) | Δx search [s] (CPU) | Spheres / visibility "
         "[s] | Precomputation [s] (CPU) | Pairs (non-zero) | Memory [MB] | MB / 1000 spheres | "
         "RSS / peak [MB] | Path nodes | Expanded nodes | Search avg / median (CPU) [ms] | Exact "
         "search (CPU) [ms] | Cost over exact, mean / max [%] | "
         "Post-processing avg / "
         "median (CPU) [ms] |\n"
      << "|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
         "---:|---:|---:|"
         "\n";
  for (const Row& r : rows)
    std::cout << "| " << r.scene << " | " << r.budget << " | " << r.spheres << " | "
              << fixed(r.dx, 3) << " | " << r.nodes << " | " << r.table
              << (r.table == "clustered" ? " (" + std::to_string(r.clusters) + ")" : "") << " | "
              << fixed(r.tableMB, 1) << " | " << fixed(r.tableError, 4) << " | "
              << fixed(r.budgetSeconds, 1) << " (" << fixed(r.budgetCpuSeconds, 1) << ") | "
              << fixed(r.sphereSeconds, 1) << " / " << fixed(r.visibilitySeconds, 1) << " | "
              << fixed(r.sphereSeconds + r.visibilitySeconds, 1) << " ("
              << fixed(r.buildCpuSeconds, 1) << ") | " << r.pairs << " (" << r.nonZero << ") | "
              << fixed(r.memoryMB, 1) << " | "
              << fixed(1000.0 * r.memoryMB / std::max<std::size_t>(1, r.spheres), 2) << " | "
              << fixed(r.rssMB, 0) << " / " << fixed(r.peakMB, 0) << " | " << fixed(r.pathNodes, 1)
              << " | " << fixed(r.expandedNodes, 0) << " | " << fixed(r.searchMs, 2) << " / "
              << fixed(r.searchMedianMs, 2) << " (" << fixed(r.searchCpuMs, 2) << ") | "
              << (r.corridor ? fixed(r.exactCpuMs, 2) + " | " + fixed(r.excessMean, 3) + " / " +
                                   fixed(r.excessMax, 3)
                             : std::string("– (exact) | –"))
              << " | " << fixed(r.postMs, 2) << " / " << fixed(r.postMedianMs, 2) << " ("
              << fixed(r.postCpuMs, 2) << ") |\n";
}

// One block per scene (gnuplot's index), headed by a line whose first word is the scene's
// name (scale.gp's columnheader), one line per budget.
void writeDat(const std::string& file, const std::vector<Row>& rows) {
  std::ofstream out(file);
  // The columns after the first (spheres; in a block's header line, the scene's name).
  constexpr const char* columns =
      "dx sphere_s visibility_s precompute_s memory_mb mb_per_1000 rss_mb peak_mb pairs nonzero "
      "search_ms search_median_ms post_ms post_median_ms cluster_s cluster_cpu_s "
      "cluster_mb_per_1000 table_error cluster_error search_cpu_ms post_cpu_ms build_cpu_s "
      "budget_s budget_cpu_s clustered expanded exact_cpu_ms excess_mean excess_max\n";
  out << "# bench_scale: spheres " << columns;
  std::string scene;
  for (const Row& r : rows) {
    if (r.scene != scene) {
      if (!scene.empty()) out << "\n\n";
      scene = r.scene;
      out << scene << ' ' << columns;
    }
    out << r.spheres << ' ' << r.dx << ' ' << r.sphereSeconds << ' ' << r.visibilitySeconds << ' '
        << r.sphereSeconds + r.visibilitySeconds << ' ' << r.memoryMB << ' '
        << 1000.0 * r.memoryMB / std::max<std::size_t>(1, r.spheres) << ' ' << r.rssMB << ' '
        << r.peakMB << ' ' << r.pairs << ' ' << r.nonZero << ' ' << r.searchMs << ' '
        << r.searchMedianMs << ' ' << r.postMs << ' ' << r.postMedianMs << ' ' << r.clusterSeconds
        << ' ' << r.clusterCpuSeconds << ' '
        << 1000.0 * r.clusterMB / std::max<std::size_t>(1, r.spheres) << ' ' << r.tableError << ' '
        << r.clusterError << ' ' << r.searchCpuMs << ' ' << r.postCpuMs << ' ' << r.buildCpuSeconds
        << ' ' << r.budgetSeconds << ' ' << r.budgetCpuSeconds << ' '
        << (r.table == "clustered" ? 1 : 0) << ' ' << r.expandedNodes << ' ' << r.exactCpuMs << ' '
        << r.excessMean << ' ' << r.excessMax << '\n';
  }
  if (!out) throw camctl::Error("cannot write '" + file + "'");
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("bench_scale", [&] {
    osg::setNotifyLevel(osg::WARN);
    const std::optional<Options> o = parse(argc, argv);
    if (!o) return 0;
    std::vector<Row> rows;
    for (const std::string& path : camctl::bench::expandScenes(o->scenes)) {
      const camctl::bench::PlanningScene planning = camctl::bench::loadPlanningScene(path);
      for (const std::size_t budget : o->budgets) {
        rows.push_back(measure(path, planning, budget, *o));
        print({rows.back()}, *o);  // as it goes: a 30 000-sphere build takes minutes
        printVisibility({rows.back()}, *o);
      }
    }
    print(rows, *o);
    printVisibility(rows, *o);
    if (!o->dat.empty()) writeDat(o->dat, rows);
    return 0;
  });
}
