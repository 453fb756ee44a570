// camctl-roadmap: precompute, inspect and render the visibility-aware roadmap of a scene
// (thesis ch. 3 §2.1, Fig. 2, Table 1); see RoadmapOptions::usage().

#include <opencv2/core/utils/logger.hpp>
#include <osg/Group>
#include <osg/Notify>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>

#include "RoadmapOptions.h"
#include "RoadmapReport.h"
#include "camctl/AtomicOutput.h"
#include "camctl/Error.h"
#include "camctl/planning/RoadmapBudget.h"
#include "camctl/planning/RoadmapFile.h"
#include "common/CameraPath.h"
#include "common/FrameRenderer.h"
#include "common/FrameWriter.h"
#include "common/MemoryBudget.h"
#include "common/PlanningScene.h"
#include "common/ProgressBar.h"
#include "common/RunTool.h"
#include "common/SceneLoader.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/RoadmapNode.h"
#include "osgCamCtl/SceneCollision.h"

namespace fs = std::filesystem;
using camctl::roadmap::RoadmapOptions;

namespace {

// OSG's notices and OpenCV's info logs would bury the one-line error; their warnings and
// errors stay. The usual environment variables still override this.
void quietLibraries() {
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::WARN);
  if (!std::getenv("OPENCV_LOG_LEVEL"))
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
}

// Refuses a Δx whose grid, spheres and visibility pairs would not fit the memory budget,
// before anything is allocated (camctl/planning/RoadmapEstimate.h).
void requireMemory(const camctl::CollisionScene& scene, const camctl::RoadmapSettings& settings) {
  if (scene.triangles().empty()) return;  // no geometry: the builder says so
  camctl::cli::MemoryBudget::requireRoadmap(settings.bounds.value_or(scene.bounds()), settings);
}

// The settings to build with: the command line's, or with the Δx camctl::RoadmapBudget
// picks for --spheres (each grid of the search passes the memory check first).
camctl::RoadmapSettings chooseSettings(const camctl::CollisionScene& scene,
                                       const RoadmapOptions& options,
                                       camctl::common::ProgressBar& bar) {
  if (!options.sphereBudget) return options.settings;
  const int grids = camctl::RoadmapBudget::kDefaultPasses + 1;
  int grid = 0;
  const camctl::RoadmapBudget::Choice choice = camctl::RoadmapBudget::choose(
      scene, options.budgetSettings(), *options.sphereBudget, camctl::RoadmapBudget::kDefaultPasses,
      [&](const camctl::RoadmapSettings& settings) {
        requireMemory(scene, settings);
        bar.update("Δx search", static_cast<float>(grid++) / static_cast<float>(grids));
      });
  bar.finish();
  std::printf(
      "Δx %g chosen for --spheres %zu (free share %.0f%%, %d placement passes: %zu spheres)\n",
      choice.cellSize, *options.sphereBudget, 100.0 * choice.freeShare, choice.passes,
      choice.placed);
  std::fflush(stdout);
  return options.settingsAt(choice.cellSize);
}

int build(RoadmapOptions options) {
  // Reserved first: an unwritable output, or one that is the scene itself, is reported
  // before the (long) build.
  camctl::AtomicOutput output(options.output, "roadmap file");
  output.refuseInput(options.scene);
  const osg::ref_ptr<osg::Node> scene = camctl::view::SceneLoader::loadOne(options.scene);
  // A Quake 3 level: its brushes, opaque faces, and its spawn and item origins as seeds
  // unless --seed-point names others (common/PlanningScene).
  const camctl::common::PlanningScene planning =
      camctl::common::PlanningScene::of({options.scene}, *scene);
  if (options.settings.seeds.empty()) options.settings.seeds = planning.seeds;
  const std::shared_ptr<const camctl::CollisionScene>& collision = planning.collision;
  camctl::common::ProgressBar bar;
  camctl::RoadmapBuilder::Progress progress;
  if (bar.enabled())
    progress = [&bar](std::string_view stage, float fraction) { bar.update(stage, fraction); };
  // Errors of the search and the build name the scene; the memory refusal names its options.
  auto naming = [&](auto work) {
    try {
      return work();
    } catch (const camctl::Error& error) {
      bar.finish();
      throw camctl::Error(std::string("cannot build the roadmap of scene '")
                              .append(options.scene)
                              .append("': ")
                              .append(error.what()));
    }
  };
  const camctl::RoadmapSettings settings =
      naming([&] { return chooseSettings(*collision, options, bar); });
  requireMemory(*collision, settings);
  const osg::ref_ptr<osgCamCtl::RoadmapNode> node = naming([&] {
    return osgCamCtl::RoadmapNode::build(collision, settings, progress, planning.occluders);
  });
  bar.finish();
  const std::vector<std::uint8_t> bytes = camctl::RoadmapFile::encode(*node->getRoadmap());
  output.write({reinterpret_cast<const char*>(bytes.data()), bytes.size()});
  output.commit();
  std::cout << "roadmap of '" << options.scene << "' written to '" << options.output << "'\n";
  camctl::roadmap::RoadmapReport::printTable1(std::cout, *node->getRoadmap());
  return 0;
}

int info(const RoadmapOptions& options) {
  const camctl::Roadmap roadmap = camctl::RoadmapFile::read(options.roadmapFile);
  std::error_code error;
  const auto bytes = fs::file_size(options.roadmapFile, error);
  std::cout << "roadmap file '" << options.roadmapFile << "' (format version "
            << camctl::RoadmapFile::versionOf(options.roadmapFile) << ", " << (error ? 0 : bytes)
            << " bytes)\n";
  camctl::roadmap::RoadmapReport::printTable1(std::cout, roadmap);
  camctl::roadmap::RoadmapReport::printSettings(std::cout, roadmap);
  return 0;
}

int render(const RoadmapOptions& options) {
  // Cheap checks first: an unwritable output is reported before anything loads.
  camctl::view::FrameWriter writer(options.output, options.size, 1);
  const osg::ref_ptr<osg::Node> scene = camctl::view::SceneLoader::loadOne(options.scene);
  const camctl::common::PlanningScene planning =
      camctl::common::PlanningScene::of({options.scene}, *scene);
  const camctl::TriangleSoup& triangles = planning.collision->triangles();
  // Also checks that the roadmap was built for this scene (triangle fingerprint).
  auto roadmap = std::make_shared<const camctl::Roadmap>(
      camctl::RoadmapFile::read(options.roadmapFile, triangles));

  const osg::Vec3 focus(*options.focus);
  camctl::Aabb region = triangles.bounds();
  region.extend(roadmap->bounds());
  if (region.distance(osgCamCtl::toEigen(focus)) > 0.01f * region.diagonal()) {
    char text[160];
    std::snprintf(text, sizeof text, "option '--focus': %g,%g,%g lies outside the scene", focus.x(),
                  focus.y(), focus.z());
    throw camctl::Error(text);
  }

  osg::ref_ptr<osgCamCtl::RoadmapNode> node = new osgCamCtl::RoadmapNode(roadmap);
  node->setFileName(options.roadmapFile);
  node->setVisualization(options.show);
  node->setFocus(focus);
  if (options.opacity) node->setSphereOpacity(*options.opacity);
  if (options.wireframe) node->setSphereStyle(osgCamCtl::RoadmapNode::Wireframe);
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->addChild(scene);
  root->addChild(node);

  camctl::view::FrameRenderer renderer(options.size, root.get());
  camctl::view::LookAt look = camctl::view::CameraPath::home(
      root->getBound(), camctl::view::FrameRenderer::kFovy, renderer.aspect());
  if (options.eye) look.eye = *options.eye;
  if (options.center) look.center = *options.center;
  if (options.up) look.up = *options.up;
  const camctl::view::CameraPath camera = camctl::view::CameraPath::fixed(look);
  renderer.render(camera.viewMatrix(0, 1), 0);
  writer.write(0, renderer.color());
  writer.commit();

  const std::vector<float> p = node->getFocusVisibility();
  const auto visible = std::count_if(p.begin(), p.end(), [](float v) { return v >= 0.5f; });
  std::cout << "wrote '" << options.output << "' (" << options.size.width << "x"
            << options.size.height << "): focus sphere " << node->getFocusSphere().value_or(0)
            << " of " << roadmap->sphereCount() << ", " << visible
            << " spheres visible from it (p >= 0.5)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  quietLibraries();
  return camctl::cli::runTool("camctl-roadmap", [&] {
    const RoadmapOptions options = RoadmapOptions::parse(argc, argv);
    if (options.help) {
      std::fputs(RoadmapOptions::usage().c_str(), stdout);
      return 0;
    }
    switch (options.command) {
      case RoadmapOptions::Command::Build:
        return build(options);
      case RoadmapOptions::Command::Info:
        return info(options);
      case RoadmapOptions::Command::Render:
        return render(options);
    }
    return 2;
  });
}
