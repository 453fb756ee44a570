#include "TriangleCounter.h"

#include <osg/Drawable>
#include <osg/NodeVisitor>
#include <osg/TriangleFunctor>

namespace camctl::view {

namespace {

struct CountTriangle {
  std::uint64_t triangles = 0;
  void operator()(const osg::Vec3&, const osg::Vec3&, const osg::Vec3&) { ++triangles; }
};

class CountVisitor : public osg::NodeVisitor {
 public:
  CountVisitor() : osg::NodeVisitor(TRAVERSE_ACTIVE_CHILDREN) {}
  void apply(osg::Drawable& drawable) override {
    osg::TriangleFunctor<CountTriangle> counter;
    drawable.accept(counter);
    triangles += counter.triangles;
  }
  std::uint64_t triangles = 0;
};

}  // namespace

std::uint64_t TriangleCounter::count(osg::Node& scene) {
  CountVisitor visitor;
  scene.accept(visitor);
  return visitor.triangles;
}

}  // namespace camctl::view
