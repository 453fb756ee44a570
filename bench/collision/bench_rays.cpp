// bench_rays: ray casts against an OpenArena level (metres), camctl::CollisionScene
// against its peer, a plain single-threaded btCollisionWorld::rayTest loop.
//
//   bench_rays [--map oa_dm1] [--rays 200000] [--runs 5] [--seed 1] [--cache DIR]
//
// Rays model camera-visibility queries: each starts at a point inside the level's hull
// (rays along all six axis directions from it hit geometry) and goes a uniform 2-40 m in
// a uniformly random direction; a fixed seed makes the ray set the same in every run.
// Prints a markdown table of median rays/s over the runs (methods timed in interleaved
// rounds) and checks that every method agrees with Bullet's answers ray by ray; exits 1
// if they do not. Smoke run: bench_rays --rays 2000 --runs 1.
#include <btBulletCollisionCommon.h>

#include <osg/Notify>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "camctl/DeterministicRandom.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/geometry/ParallelFor.h"
#include "common/CliApp.h"
#include "common/ValueParsers.h"
#include "osgCamCtl/SceneCollision.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

namespace {

struct Options {
  std::string map = "oa_dm1";
  std::size_t rays = 200000;
  int runs = 5;
  std::uint32_t seed = 1;
  std::string cache;
};

// nullopt for --help (printed); throws camctl::Error naming the option for bad values.
std::optional<Options> parse(int argc, char** argv) {
  Options o;
  camctl::cli::CliApp app("bench_rays",
                          "SceneCollision rays/s on an OpenArena level against a plain "
                          "btCollisionWorld::rayTest loop.");
  camctl::cli::CliApp::addText(app, "--map", o.map, "OpenArena map (default oa_dm1)")
      ->type_name("M");
  camctl::cli::CliApp::addValue(app, "--rays", camctl::cli::CliApp::integer(o.rays, 1, 1000000000),
                                "rays per run (default 200000)")
      ->type_name("N");
  camctl::cli::CliApp::addValue(app, "--runs", camctl::cli::CliApp::integer(o.runs, 1, 1000000),
                                "runs, median (default 5)")
      ->type_name("K");
  camctl::cli::CliApp::addValue(
      app, "--seed", camctl::cli::CliApp::integer(o.seed, 0, 4294967295LL), "ray seed (default 1)")
      ->type_name("S");
  camctl::cli::CliApp::addText(app, "--cache", o.cache, "unpacked-level cache folder")
      ->type_name("DIR");
  if (!app.parseOrPrintHelp(argc, argv)) return std::nullopt;
  return o;
}

// Uniform on the unit sphere, from DeterministicRandom's single-precision draws (raw
// std::mt19937 bits, so the rays are identical across standard libraries).
Eigen::Vector3f randomDirection(camctl::DeterministicRandom& random) {
  const float z = random.uniformFloat(-1.0f, 1.0f);
  const float phi = random.uniformFloat(0.0f, 2.0f * std::numbers::pi_v<float>);
  const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

std::vector<camctl::Ray> makeRays(const camctl::CollisionScene& scene, std::size_t count,
                                  std::uint32_t seed) {
  camctl::DeterministicRandom random(seed);
  const camctl::Aabb& box = scene.bounds();
  const float reach = box.diagonal();
  // Camera positions: points of the bounds from which all six axis rays hit geometry.
  std::vector<Eigen::Vector3f> origins;
  const std::size_t wanted = std::min<std::size_t>(count, 4096);
  for (std::size_t tries = 0; origins.size() < wanted && tries < 1000 * wanted; ++tries) {
    const Eigen::Vector3f p(random.uniformFloat(box.min.x(), box.max.x()),
                            random.uniformFloat(box.min.y(), box.max.y()),
                            random.uniformFloat(box.min.z(), box.max.z()));
    bool enclosed = true;
    for (int axis = 0; axis < 3 && enclosed; ++axis)
      for (float sign : {-1.0f, 1.0f})
        enclosed = enclosed && scene.anyHit(p, p + sign * reach * Eigen::Vector3f::Unit(axis));
    if (enclosed) origins.push_back(p);
  }
  if (origins.empty()) throw camctl::Error("found no point inside the level's hull");
  std::vector<camctl::Ray> rays(count);
  for (camctl::Ray& ray : rays) {
    ray.from = origins[random.bits() % origins.size()];
    // Direction first, then length: the order GCC gave the former one-line expression.
    const Eigen::Vector3f direction = randomDirection(random);
    ray.to = ray.from + random.uniformFloat(2.0f, 40.0f) * direction;
  }
  return rays;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Method {
  std::string name;
  unsigned threads;
  std::function<void()> body;
  std::vector<double> rates;       // rays per wall-clock second, one per run
  std::vector<double> cpuSeconds;  // CPU time of all threads, one per run
};

// One untimed warm-up call of each method, then `runs` rounds that time every method once:
// interleaving spreads the load of a shared machine over all methods alike.
void measure(std::vector<Method>& methods, std::size_t rays, int runs) {
  for (Method& m : methods) m.body();
  for (int r = 0; r < runs; ++r)
    for (Method& m : methods) {
      const double cpu = processCpuSeconds();
      const auto start = std::chrono::steady_clock::now();
      m.body();
      const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
      m.cpuSeconds.push_back(processCpuSeconds() - cpu);
      m.rates.push_back(static_cast<double>(rays) / wall.count());
    }
}

// What the machine gives right now: the speed-up of a pure arithmetic loop (no memory
// traffic, no shared state) spread by parallelFor over `threads` workers. On a shared
// machine this bounds what any parallel method can show.
double calibrationSpeedup(unsigned threads) {
  std::vector<std::uint64_t> sink(64);
  auto spin = [&](std::size_t i) {
    std::uint64_t x = i + 1;
    for (int k = 0; k < 2000000; ++k) x ^= x << 13, x ^= x >> 7, x ^= x << 17;  // xorshift
    sink[i] = x;
  };
  auto seconds = [&](unsigned t) {
    std::vector<double> runs;
    for (int r = 0; r < 3; ++r) {
      const auto start = std::chrono::steady_clock::now();
      camctl::parallelFor(sink.size(), t, spin, 1);
      runs.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return median(runs);
  };
  const double one = seconds(1);
  return one / seconds(threads);
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one.empty() ? "unknown" : one + " " + five + " " + fifteen;
}

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::FATAL);
  try {
    const std::optional<Options> parsed = parse(argc, argv);
    if (!parsed) return 0;
    const Options& options = *parsed;
    const osgCamCtl::OpenArenaLevel arena(options.cache);
    osg::ref_ptr<osg::Node> level = arena.load(options.map);
    const camctl::CollisionScene scene(osgCamCtl::SceneCollision::triangles(*level));
    level = nullptr;
    btCollisionWorld* world = scene.world();
    if (!world) throw camctl::Error("map '" + options.map + "' has no triangles");

    const std::vector<camctl::Ray> rays = makeRays(scene, options.rays, options.seed);
    const std::size_t n = rays.size();
    const unsigned cores = camctl::resolveThreadCount(0);
    const Eigen::Vector3f size = scene.bounds().size();
    std::printf("bench_rays: map %s, %zu triangles, bounds %.1f x %.1f x %.1f m\n",
                options.map.c_str(), scene.triangles().triangleCount(), size.x(), size.y(),
                size.z());
    const double calibrationBefore = calibrationSpeedup(cores);
    std::printf(
        "%zu rays (seed %u, 2-40 m from points inside the hull), %d runs, median; "
        "%u hardware threads; load average before: %s\n\n",
        n, options.seed, options.runs, cores, loadAverage().c_str());

    // (a) The peer: what a Bullet user writes, one ray at a time through the world.
    std::vector<char> peerHit(n);
    std::vector<float> peerFraction(n);
    auto bulletLoop = [&] {
      for (std::size_t i = 0; i < n; ++i) {
        const btVector3 from(rays[i].from.x(), rays[i].from.y(), rays[i].from.z());
        const btVector3 to(rays[i].to.x(), rays[i].to.y(), rays[i].to.z());
        btCollisionWorld::ClosestRayResultCallback callback(from, to);
        world->rayTest(from, to, callback);
        peerHit[i] = callback.hasHit();
        peerFraction[i] = callback.m_closestHitFraction;
      }
    };
    std::vector<camctl::RayHit> closest(n);
    std::unique_ptr<bool[]> anyBuffer(new bool[n]);  // std::vector<bool> has no span
    const std::span<bool> anySpan(anyBuffer.get(), n);

    std::vector<Method> methods;
    methods.push_back({"btCollisionWorld::rayTest loop (peer)", 1, bulletLoop, {}, {}});
    methods.push_back(
        {"CollisionScene::closestHits", 1, [&] { scene.closestHits(rays, closest, 1); }, {}, {}});
    methods.push_back({"CollisionScene::closestHits",
                       cores,
                       [&] { scene.closestHits(rays, closest, cores); },
                       {},
                       {}});
    methods.push_back(
        {"CollisionScene::anyHits", 1, [&] { scene.anyHits(rays, anySpan, 1); }, {}, {}});
    methods.push_back(
        {"CollisionScene::anyHits", cores, [&] { scene.anyHits(rays, anySpan, cores); }, {}, {}});
    measure(methods, n, options.runs);

    std::printf("| method | threads | median rays/s | ratio vs Bullet loop |\n");
    std::printf("|---|---:|---:|---:|\n");
    const double peerRate = median(methods[0].rates);
    for (const Method& m : methods)
      std::printf("| %s | %u | %.0f | %.2f |\n", m.name.c_str(), m.threads, median(m.rates),
                  median(m.rates) / peerRate);
    // Speed-up in wall-clock time, and the CPU time the threads spent on the same work
    // relative to one thread (1.00: no parallel overhead; on a busy machine the wall-clock
    // speed-up falls short of the thread count while this stays near 1).
    auto report = [&](const char* name, const Method& one, const Method& all) {
      std::printf(
          "%s: all-cores / single-thread speed-up %.2fx on %u threads; CPU time %.2fx "
          "that of one thread\n",
          name, median(all.rates) / median(one.rates), all.threads,
          median(all.cpuSeconds) / median(one.cpuSeconds));
    };
    std::printf("\n");
    report("closestHits", methods[1], methods[2]);
    report("anyHits", methods[3], methods[4]);
    std::printf(
        "machine check: a pure arithmetic loop speeds up %.2fx before, %.2fx after on %u "
        "threads (below ~1.9: the machine is busy and the speed-ups above are capped)\n",
        calibrationBefore, calibrationSpeedup(cores), cores);

    // Agreement with the peer, ray by ray.
    std::size_t peerHits = 0, closestHitsCount = 0, anyHitsCount = 0, disagree = 0;
    float maxFractionError = 0.0f;
    for (std::size_t i = 0; i < n; ++i) {
      peerHits += peerHit[i];
      closestHitsCount += closest[i].hit;
      anyHitsCount += anySpan[i];
      if (bool(peerHit[i]) != closest[i].hit || closest[i].hit != anySpan[i]) ++disagree;
      if (peerHit[i] && closest[i].hit)
        maxFractionError =
            std::max(maxFractionError, std::abs(peerFraction[i] - closest[i].fraction));
    }
    const bool agree = disagree == 0 && maxFractionError <= 1e-6f;
    std::printf(
        "hits: Bullet loop %zu, closestHits %zu, anyHits %zu of %zu (%.1f%% hit); "
        "%zu rays disagree, max |fraction difference| %.2g: %s\n",
        peerHits, closestHitsCount, anyHitsCount, n, 100.0 * peerHits / n, disagree,
        maxFractionError, agree ? "agree" : "DISAGREE");
    std::printf("load average after: %s\n", loadAverage().c_str());
    return agree ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_rays: %s\n", e.what());
    return 2;
  }
}
