#pragma once
// Counts the triangles a scene draws: every drawable on every active path (so shared
// geometry counts once per instance, and only the chosen child of a switch or the
// nearest LOD), quads, strips and fans converted as osg::TriangleFunctor converts them.
#include <cstdint>

#include <osg/Node>

namespace camctl::view {

class TriangleCounter {
 public:
  static std::uint64_t count(osg::Node& scene);
};

}  // namespace camctl::view
