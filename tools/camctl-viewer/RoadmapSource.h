#pragma once
// Where camctl-viewer's roadmap comes from: a .camroadmap file checked against the scene
// (its triangle fingerprint), or a roadmap built at start-up with a progress bar on stderr.
// Both plan on common::PlanningScene: a Quake 3 level's brushes and opaque faces, its free
// space kept connected to its spawn points.
#include <optional>
#include <string>

#include <osg/ref_ptr>

#include "common/PlanningScene.h"
#include "osgCamCtl/RoadmapNode.h"

namespace camctl::viewer {

class RoadmapSource {
 public:
  // About this many spheres for the default Δx (camctl::RoadmapBudget, the rule of
  // camctl-roadmap and the benches): fine enough for the sample scenes and levels, and
  // built in a few seconds on two cores.
  static constexpr std::size_t kDefaultSpheres = 1000;

  // Reads `file` for `scene`; throws camctl::Error naming the file when it is missing,
  // corrupt or built for another scene.
  static osg::ref_ptr<osgCamCtl::RoadmapNode> load(const common::PlanningScene& scene,
                                                   const std::string& file);
  // Builds the roadmap of `scene` with Δx `cellSize` (default: RoadmapBudget's for
  // kDefaultSpheres spheres). Every grid is checked against the memory budget first.
  // Throws camctl::Error for a scene without triangles or a Δx beyond the budget.
  static osg::ref_ptr<osgCamCtl::RoadmapNode> build(const common::PlanningScene& scene,
                                                    std::optional<float> cellSize);
};

}  // namespace camctl::viewer
