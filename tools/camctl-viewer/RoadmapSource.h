#pragma once
// Where camctl-viewer's roadmap comes from: a .camroadmap file checked against the scene
// (its triangle fingerprint), or a roadmap built at start-up with a progress bar on stderr
// (when it is a terminal).
#include <optional>
#include <string>

#include <osg/Node>
#include <osg/ref_ptr>

#include "osgCamCtl/RoadmapNode.h"

namespace camctl::viewer {

class RoadmapSource {
 public:
  // About this many spheres for the default Δx: a fine enough roadmap for the sample
  // scenes that builds in a few seconds on two cores.
  static constexpr std::size_t kDefaultSpheres = 1000;

  // Reads `file` for `scene`; throws camctl::Error naming the file when it is missing,
  // corrupt or built for another scene.
  static osg::ref_ptr<osgCamCtl::RoadmapNode> load(osg::Node& scene, const std::string& file);
  // Builds the roadmap of `scene` with Δx `cellSize` (default: RoadmapSettings::
  // roughCellSize for kDefaultSpheres spheres in the scene's triangles' box). Throws
  // camctl::Error for a scene without triangles.
  static osg::ref_ptr<osgCamCtl::RoadmapNode> build(osg::Node& scene,
                                                    std::optional<float> cellSize);
};

}  // namespace camctl::viewer
