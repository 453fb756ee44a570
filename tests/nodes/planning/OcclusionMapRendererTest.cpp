// GPU occlusion maps (thesis ch. 3 §2.2, Fig. 4) against the CPU ray caster on the same
// scene, and the queued mode of ch. 3 §3.1: a planning thread asks for maps while the main
// thread renders frames, and shutdown never leaves a request waiting.
#include "osgCamCtl/OcclusionMapRenderer.h"

#include <gtest/gtest.h>

#include <osg/Group>
#include <osgDB/ReadFile>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "TransitionScenes.h"
#include "camctl/Error.h"
#include "camctl/planning/CoarsePlanner.h"
#include "camctl/planning/RayCastOcclusionMapSource.h"
#include "camctl/planning/TransitionPlanner.h"
#include "osgCamCtl/HeadlessContext.h"

using camctl::OcclusionMap;
using camctl::OcclusionMapView;
using osgCamCtl::OcclusionMapRenderer;
using transition_test::hall;

namespace {

struct Agreement {
  double all = 0.0;     // share of all pixels with the same class
  double inside = 0.0;  // among the pixels either map has inside the sphere
  int hidden = 0, visible = 0;
};

Agreement compare(const OcclusionMap& a, const OcclusionMap& b) {
  Agreement result;
  int same = 0, inside = 0, sameInside = 0;
  const int n = a.size() * a.size();
  for (int i = 0; i < n; ++i) {
    const auto pa = a.pixels()[i], pb = b.pixels()[i];
    same += pa == pb;
    if (pa != OcclusionMap::Outside || pb != OcclusionMap::Outside) {
      ++inside;
      sameInside += pa == pb;
    }
    result.hidden += pb == OcclusionMap::Hidden;
    result.visible += pb == OcclusionMap::Visible;
  }
  result.all = static_cast<double>(same) / n;
  result.inside = inside ? static_cast<double>(sameInside) / inside : 1.0;
  return result;
}

// Views of spheres in partial visibility (0 < p < 1) from the given foci: the maps that
// the refinement renders, with hidden and visible pixels both present.
std::vector<OcclusionMapView> partialViews(const std::shared_ptr<const camctl::Roadmap>& roadmap,
                                           const std::vector<Eigen::Vector3f>& foci, int size,
                                           std::size_t perFocus) {
  const camctl::CoarsePlanner planner(roadmap, camctl::PlannerSettings{});
  std::vector<OcclusionMapView> views;
  for (const Eigen::Vector3f& focus : foci) {
    const std::vector<float> row = planner.visibilityRow(planner.focusSphere(focus));
    std::vector<std::uint32_t> partial;
    for (std::uint32_t i = 0; i < row.size(); ++i)
      if (row[i] > 0.1f && row[i] < 0.9f) partial.push_back(i);
    const std::size_t step = std::max<std::size_t>(1, partial.size() / perFocus);
    for (std::size_t k = 0; k < partial.size() && k / step < perFocus; k += step)
      if (auto view = OcclusionMapView::around(focus, roadmap->spheres()[partial[k]], size))
        views.push_back(*view);
  }
  return views;
}

// In the hall: foci north of the wall, in the south-west corner and in the north-east.
std::vector<OcclusionMapView> partialViews(int size, std::size_t perFocus) {
  return partialViews(
      hall().roadmap->getRoadmap(),
      {Eigen::Vector3f(12, 10, 2), Eigen::Vector3f(3, 2, 1.5f), Eigen::Vector3f(20, 9, 3)}, size,
      perFocus);
}

// Every pair agrees on ≥ 95 % of all pixels and of the pixels inside the sphere; returns
// the worst agreement inside the spheres and counts the CPU's hidden/visible pixels.
double expectAgreement(OcclusionMapRenderer& gpu, camctl::OcclusionMapSource& cpu,
                       const std::vector<OcclusionMapView>& views, int& hidden, int& visible) {
  double worst = 1.0;
  for (const OcclusionMapView& view : views) {
    const OcclusionMap a = gpu.render(view);
    const OcclusionMap b = cpu.render(view);
    EXPECT_EQ(a.size(), view.size);
    const Agreement agreement = compare(a, b);
    EXPECT_GE(agreement.all, 0.95)
        << "focus " << view.eye.transpose() << " sphere " << view.sphere.center.transpose();
    EXPECT_GE(agreement.inside, 0.95)
        << "focus " << view.eye.transpose() << " sphere " << view.sphere.center.transpose();
    worst = std::min(worst, agreement.inside);
    hidden += agreement.hidden;
    visible += agreement.visible;
  }
  return worst;
}

const OcclusionMapView& someView() {
  static const OcclusionMapView view = partialViews(32, 1).front();
  return view;
}

}  // namespace

TEST(OcclusionMapRenderer, GpuMapsAgreeWithRayCasting) {
  osg::ref_ptr<OcclusionMapRenderer> gpu = new OcclusionMapRenderer(hall().node.get());
  camctl::RayCastOcclusionMapSource cpu(*hall().roadmap->getCollision());
  const std::vector<OcclusionMapView> views = partialViews(48, 4);
  ASSERT_GE(views.size(), 9u);
  int hidden = 0, visible = 0;
  const double worst = expectAgreement(*gpu, cpu, views, hidden, visible);
  // The maps are not trivial: both classes occur.
  EXPECT_GT(hidden, 100);
  EXPECT_GT(visible, 100);
  EXPECT_EQ(gpu->renderedMaps(), views.size());
  std::cout << "[ figures  ] hall: " << views.size() << " GPU/CPU map pairs (48x48), worst "
            << "agreement inside the spheres " << worst << std::endl;

  // Control: without occluders the GPU sees everything, which the CPU does not.
  osg::ref_ptr<OcclusionMapRenderer> blind = new OcclusionMapRenderer(new osg::Group);
  double blindAgreement = 0.0;
  for (const OcclusionMapView& view : views)
    blindAgreement += compare(blind->render(view), cpu.render(view)).inside / views.size();
  EXPECT_LT(blindAgreement, 0.9);
}

TEST(OcclusionMapRenderer, GpuMapsAgreeWithRayCastingInTheTown) {
  // media/scenes/town.osgt (lit, materials, 3912 triangles) with a coarse roadmap.
  osg::ref_ptr<osg::Node> town =
      osgDB::readRefNodeFile(std::string(CAMCTL_SOURCE_DIR).append("/media/scenes/town.osgt"));
  ASSERT_TRUE(town.valid());
  camctl::RoadmapSettings settings;
  settings.cellSize = 4.0f;
  settings.visibilityRays = 16;
  osg::ref_ptr<osgCamCtl::RoadmapNode> roadmap = osgCamCtl::RoadmapNode::build(*town, settings);
  const auto spheres = roadmap->getRoadmap()->spheres();
  ASSERT_GT(spheres.size(), 20u);
  std::vector<Eigen::Vector3f> foci;
  for (std::size_t k = 0; k < 4; ++k) foci.push_back(spheres[k * spheres.size() / 4].center);
  const std::vector<OcclusionMapView> views = partialViews(roadmap->getRoadmap(), foci, 48, 3);
  ASSERT_GE(views.size(), 6u);
  osg::ref_ptr<OcclusionMapRenderer> gpu = new OcclusionMapRenderer(town.get());
  camctl::RayCastOcclusionMapSource cpu(*roadmap->getCollision());
  int hidden = 0, visible = 0;
  const double worst = expectAgreement(*gpu, cpu, views, hidden, visible);
  EXPECT_GT(hidden, 100);
  EXPECT_GT(visible, 100);
  std::cout << "[ figures  ] town: " << spheres.size() << " spheres, " << views.size()
            << " GPU/CPU map pairs (48x48), worst agreement inside the spheres " << worst
            << std::endl;
}

TEST(OcclusionMapRenderer, DepthIsClassifiedAgainstTheChordEntry) {
  // A synthetic depth buffer: the centre pixel's ray enters the sphere at distance 9.
  OcclusionMapView view = *OcclusionMapView::around({0, 0, 0}, camctl::Sphere{{10, 0, 0}, 1.0f}, 9);
  double zNear = 0, zFar = 0;
  OcclusionMapRenderer::clipPlanes(view, zNear, zFar);
  EXPECT_GT(zFar, 11.0);
  EXPECT_LT(zNear, 0.02);
  auto windowDepth = [&](double eyeDepth) {
    return static_cast<float>((zFar / (zFar - zNear)) * (1.0 - zNear / eyeDepth));
  };
  std::vector<float> depth(81, 1.0f);  // nothing drawn: visible
  depth[40] = windowDepth(8.5);        // an occluder in front of the sphere
  OcclusionMap map = OcclusionMapRenderer::classify(view, depth.data(), zNear, zFar, 1e-3f);
  EXPECT_EQ(map.at(4, 4), OcclusionMap::Hidden);
  EXPECT_EQ(map.at(0, 0), OcclusionMap::Outside);  // corner rays miss the sphere
  depth[40] = windowDepth(9.2);  // behind the entry point (e.g. the far side's wall)
  map = OcclusionMapRenderer::classify(view, depth.data(), zNear, zFar, 1e-3f);
  EXPECT_EQ(map.at(4, 4), OcclusionMap::Visible);
  depth[40] = 1.0f;
  map = OcclusionMapRenderer::classify(view, depth.data(), zNear, zFar, 1e-3f);
  EXPECT_EQ(map.at(4, 4), OcclusionMap::Visible);
}

TEST(OcclusionMapRenderer, RendersThroughAGivenContextAndRestoresIt) {
  osgCamCtl::HeadlessContext context(32, 32);
  context.setSceneData(hall().node.get());
  context.camera()->setViewMatrixAsLookAt({12, -20, 10}, {12, 6, 2}, {0, 0, 1});
  context.frame();
  osg::ref_ptr<OcclusionMapRenderer> own = new OcclusionMapRenderer(hall().node.get());
  osg::ref_ptr<OcclusionMapRenderer> shared = new OcclusionMapRenderer(hall().node.get());
  shared->setContext(&context);
  // The own context is created on a planning thread and used from the main thread later.
  OcclusionMap a;
  std::thread planning([&] { a = own->render(someView()); });
  planning.join();
  EXPECT_EQ(a.pixels(), own->render(someView()).pixels());
  const OcclusionMap b = shared->render(someView());
  EXPECT_EQ(a.pixels(), b.pixels());
  EXPECT_EQ(context.camera()->getNumChildren(), 1u) << "the renderer detaches itself";
  // The context still renders its own scene afterwards.
  context.frame();
  EXPECT_LT(*reinterpret_cast<const float*>(context.depth()->data(16, 16)), 1.0f);
}

TEST(OcclusionMapRenderer, BadInput) {
  osg::ref_ptr<OcclusionMapRenderer> gpu = new OcclusionMapRenderer(hall().node.get());
  OcclusionMapView view = someView();
  view.size = 0;
  EXPECT_THROW(gpu->render(view), camctl::Error);
  view.size = 5000;
  EXPECT_THROW(gpu->render(view), camctl::Error);
  view = someView();
  view.eye.x() = std::numeric_limits<float>::quiet_NaN();
  try {
    gpu->render(view);
    FAIL() << "no error";
  } catch (const camctl::Error& error) {
    EXPECT_NE(std::string(error.what()).find("bad view"), std::string::npos) << error.what();
  }
  EXPECT_THROW(gpu->setTolerance(-0.1f), camctl::Error);
  EXPECT_THROW(gpu->setTolerance(std::numeric_limits<float>::quiet_NaN()), camctl::Error);
  gpu->shutdown();
  EXPECT_TRUE(gpu->isShutDown());
  EXPECT_THROW(gpu->render(someView()), camctl::Error);
}

TEST(OcclusionMapRenderer, QueuedRequestsAreRenderedByTheDrawingThread) {
  osgCamCtl::HeadlessContext context(64, 64);
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->addChild(hall().node.get());
  osg::ref_ptr<OcclusionMapRenderer> queued =
      new OcclusionMapRenderer(hall().node.get(), OcclusionMapRenderer::Queued);
  root->addChild(queued.get());
  // The occluders are the whole scene, the renderer included (it must not recurse).
  queued->setScene(root.get());
  context.setSceneData(root.get());
  context.camera()->setViewMatrixAsLookAt({12, -20, 10}, {12, 6, 2}, {0, 0, 1});
  context.frame();
  // From the thread that renders, a queued request would wait for itself.
  EXPECT_THROW(queued->render(someView()), camctl::Error);

  const std::vector<OcclusionMapView> views = partialViews(32, 2);
  std::vector<OcclusionMap> maps;
  camctl::TransitionPlan plan;
  std::string error;
  std::atomic<bool> done{false};
  std::thread planning([&] {
    try {
      for (const OcclusionMapView& view : views) maps.push_back(queued->render(view));
      // The planner's refinement with GPU maps, run from this planning thread.
      const camctl::TransitionPlanner planner(hall().roadmap->getRoadmap(),
                                              camctl::PlannerSettings{}, queued.get());
      plan = planner.plan({{2, 4, 2}, {21, 2, 2}, {12, 10, 2}});
    } catch (const std::exception& e) {
      error = e.what();
    }
    done = true;
  });
  // The main loop is the pacemaker: it keeps drawing frames until the planner is done.
  int frames = 0;
  while (!done && frames < 100000) {
    context.frame();
    ++frames;
  }
  planning.join();
  ASSERT_TRUE(error.empty()) << error;
  ASSERT_EQ(maps.size(), views.size());
  EXPECT_GT(plan.refinement.occlusionMaps, 0u);
  EXPECT_FALSE(plan.path.empty());
  EXPECT_EQ(queued->renderedMaps(), views.size() + plan.refinement.occlusionMaps);
  EXPECT_EQ(queued->pendingRequests(), 0u);

  // The same maps as the synchronous renderer and ≥ 95 % like the CPU ray caster.
  osg::ref_ptr<OcclusionMapRenderer> sync = new OcclusionMapRenderer(hall().node.get());
  camctl::RayCastOcclusionMapSource cpu(*hall().roadmap->getCollision());
  for (std::size_t i = 0; i < views.size(); ++i) {
    EXPECT_EQ(maps[i].pixels(), sync->render(views[i]).pixels()) << "view " << i;
    EXPECT_GE(compare(maps[i], cpu.render(views[i])).inside, 0.95) << "view " << i;
  }
  queued->shutdown();
  queued->setScene(nullptr);  // root holds the renderer, which held root: not a leak
  context.frame();            // nothing left to do, nothing breaks
}

TEST(OcclusionMapRenderer, ShutdownFailsWaitingRequestsInsteadOfHanging) {
  osg::ref_ptr<OcclusionMapRenderer> queued =
      new OcclusionMapRenderer(hall().node.get(), OcclusionMapRenderer::Queued);
  auto waitForPending = [&](const OcclusionMapRenderer& renderer) {
    for (int i = 0; i < 20000 && renderer.pendingRequests() == 0; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return renderer.pendingRequests();
  };
  // No frame ever comes: shutdown() releases the waiting planner with an error.
  std::string error;
  std::thread planning([&] {
    try {
      queued->render(someView());
    } catch (const camctl::Error& e) {
      error = e.what();
    }
  });
  ASSERT_EQ(waitForPending(*queued), 1u);
  queued->shutdown();
  planning.join();
  EXPECT_NE(error.find("shut down"), std::string::npos) << error;
  EXPECT_THROW(queued->render(someView()), camctl::Error);

  // Releasing the renderer while a request waits fails it too (the destructor shuts down).
  osg::ref_ptr<OcclusionMapRenderer> released =
      new OcclusionMapRenderer(hall().node.get(), OcclusionMapRenderer::Queued);
  OcclusionMapRenderer* raw = released.get();
  std::string second;
  std::thread waiting([&second, raw] {
    try {
      raw->render(someView());
    } catch (const camctl::Error& e) {
      second = e.what();
    }
  });
  ASSERT_EQ(waitForPending(*released), 1u);
  released = nullptr;
  waiting.join();
  EXPECT_NE(second.find("shut down"), std::string::npos) << second;
}
