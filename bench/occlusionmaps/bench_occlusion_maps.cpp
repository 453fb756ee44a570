// bench_occlusion_maps: what an occlusion map (thesis ch. 3 §2.2 "Path Refinement") costs
// on the GPU (osgCamCtl::OcclusionMapRenderer; synchronous through its own headless
// context, and queued as in ch. 3 §3.1: a planning thread waits while the main thread
// renders frames of the scene) and on the CPU (camctl::RayCastOcclusionMapSource on the
// same views, occupancy-grid walk with exact triangle tests), with the share of pixels on
// which they agree. Views: spheres of partial visibility seen from sphere centres.
//
//   bench_occlusion_maps [--scene FILE] [--cell DX] [--maps N] [--size PIXELS]
#include <osg/Group>
#include <osgDB/ReadFile>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "camctl/Error.h"
#include "camctl/planning/CoarsePlanner.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "common/ValueParsers.h"
#include "osgCamCtl/HeadlessContext.h"
#include "osgCamCtl/OcclusionMapRenderer.h"
#include "osgCamCtl/RoadmapNode.h"
#include "osgCamCtl/levels/BspRepair.h"

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double agreement(const camctl::OcclusionMap& a, const camctl::OcclusionMap& b) {
  std::size_t same = 0, inside = 0;
  for (std::size_t i = 0; i < a.pixels().size(); ++i)
    if (a.pixels()[i] != camctl::OcclusionMap::Outside ||
        b.pixels()[i] != camctl::OcclusionMap::Outside) {
      ++inside;
      same += a.pixels()[i] == b.pixels()[i];
    }
  return inside ? static_cast<double>(same) / inside : 1.0;
}

int run(int argc, char** argv) {
  std::string scene = std::string(CAMCTL_SOURCE_DIR).append("/media/scenes/town.osgt");
  double cell = 3.0;
  long long maps = 100, size = 32;
  using camctl::cli::CliApp;
  CliApp app("bench_occlusion_maps",
             "Cost per occlusion map (thesis ch. 3 §2.2, §3.1): the GPU renderer against the CPU "
             "ray caster on the same views, with their agreement.");
  CliApp::addText(app, "--scene", scene, "the scene (default media/scenes/town.osgt)")
      ->type_name("FILE");
  CliApp::addValue(app, "--cell", CliApp::number(cell, 0.05, 100),
                   "roadmap Δx, 0.05..100 (default 3)")
      ->type_name("X");
  CliApp::addValue(app, "--maps", CliApp::integer(maps, 1, 100000),
                   "maps per renderer, 1..100000 (default 100)")
      ->type_name("N");
  CliApp::addValue(app, "--size", CliApp::integer(size, 2, 1024),
                   "map side in pixels, 2..1024 (default 32)")
      ->type_name("N");
  if (!app.parseOrPrintHelp(argc, argv)) return 0;
  osg::ref_ptr<osg::Node> level = osgDB::readRefNodeFile(scene);
  if (!level) throw camctl::Error("cannot read scene '" + scene + "'");
  osgCamCtl::BspRepair::applyIfBsp(scene, *level);
  camctl::RoadmapSettings settings;
  settings.cellSize = static_cast<float>(cell);
  settings.visibilityRays = 16;
  osg::ref_ptr<osgCamCtl::RoadmapNode> roadmap = osgCamCtl::RoadmapNode::build(*level, settings);
  const auto& r = roadmap->getRoadmap();
  const camctl::CoarsePlanner planner(r, camctl::PlannerSettings{});

  // Views of partially visible spheres from spread-out sphere centres.
  std::vector<camctl::OcclusionMapView> views;
  const std::size_t n = r->sphereCount();
  for (std::size_t f = 0; views.size() < static_cast<std::size_t>(maps) && f < n; f += 1 + n / 16) {
    const Eigen::Vector3f focus = r->spheres()[f].center;
    const std::vector<float> row = planner.visibilityRow(planner.focusSphere(focus));
    for (std::uint32_t i = 0; i < row.size() && views.size() < static_cast<std::size_t>(maps); ++i)
      if (row[i] > 0.05f && row[i] < 0.95f)
        if (auto view =
                camctl::OcclusionMapView::around(focus, r->spheres()[i], static_cast<int>(size)))
          views.push_back(*view);
  }
  if (views.empty()) throw camctl::Error("no sphere of partial visibility in '" + scene + "'");

  camctl::OccupancyGrid grid =
      camctl::OccupancyGrid::build(roadmap->getCollision()->triangles(),
                                   roadmap->getCollision()->bounds(), settings.cellSize, 0, true);
  camctl::RayCastOcclusionMapSource cpu(*roadmap->getCollision(), &grid);
  osg::ref_ptr<osgCamCtl::OcclusionMapRenderer> sync = new osgCamCtl::OcclusionMapRenderer(level);
  sync->render(views.front());  // context creation and first compile, not timed

  std::vector<camctl::OcclusionMap> cpuMaps, gpuMaps;
  Clock::time_point start = Clock::now();
  for (const auto& view : views) cpuMaps.push_back(cpu.render(view));
  const double cpuMs = msSince(start);
  start = Clock::now();
  for (const auto& view : views) gpuMaps.push_back(sync->render(view));
  const double syncMs = msSince(start);

  // Queued: the main thread renders 320x240 frames of the level; the planning thread waits.
  osgCamCtl::HeadlessContext context(320, 240);
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->addChild(level.get());
  osg::ref_ptr<osgCamCtl::OcclusionMapRenderer> queued =
      new osgCamCtl::OcclusionMapRenderer(level, osgCamCtl::OcclusionMapRenderer::Queued);
  root->addChild(queued.get());
  context.setSceneData(root.get());
  const osg::BoundingSphere bound = level->getBound();
  context.camera()->setViewMatrixAsLookAt(
      bound.center() + osg::Vec3(0, -bound.radius(), bound.radius()), bound.center(), {0, 0, 1});
  context.frame();
  int frames = 0;
  std::atomic<bool> done{false};
  double queuedMs = 0.0;
  std::thread planning([&] {
    const Clock::time_point begin = Clock::now();
    for (const auto& view : views) queued->render(view);
    queuedMs = msSince(begin);
    done = true;
  });
  while (!done) {
    context.frame();
    ++frames;
  }
  planning.join();
  queued->shutdown();
  // The same frames without requests, for the frame cost alone.
  start = Clock::now();
  for (int i = 0; i < frames; ++i) context.frame();
  const double framesMs = msSince(start);

  double worst = 1.0, mean = 0.0;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const double a = agreement(gpuMaps[i], cpuMaps[i]);
    worst = std::min(worst, a);
    mean += a / views.size();
  }
  const double count = static_cast<double>(views.size());
  std::printf("scene %s, dx %.2f: %zu spheres, %zu maps of %lldx%lld (one thread each)\n",
              scene.c_str(), cell, n, views.size(), size, size);
  std::printf("| source | ms per map |\n|---|---:|\n");
  std::printf("| CPU ray casting (grid, exact triangles) | %.3f |\n", cpuMs / count);
  std::printf("| GPU, synchronous (own 1x1 context) | %.3f |\n", syncMs / count);
  std::printf("| GPU, queued (%d frames of 320x240; frame alone %.3f ms) | %.3f |\n", frames,
              framesMs / std::max(frames, 1), queuedMs / count);
  std::printf("GPU/CPU agreement inside the spheres: mean %.4f, worst %.4f\n", mean, worst);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("bench_occlusion_maps", [&] { return run(argc, argv); });
}
