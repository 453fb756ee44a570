#include "osgCamCtl/SceneCollision.h"

#include <osg/Camera>
#include <osg/Drawable>
#include <osg/NodeVisitor>
#include <osg/Transform>
#include <osg/TriangleFunctor>

#include <vector>

#include "osgCamCtl/EigenOsg.h"

namespace osgCamCtl {
namespace {

struct TriangleSink {
  camctl::TriangleSoup* soup = nullptr;
  osg::Matrixd toWorld;
  void operator()(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c) const {
    auto world = [&](const osg::Vec3& v) { return toEigen(osg::Vec3f(v * toWorld)); };
    soup->addTriangle(world(a), world(b), world(c));
  }
};

// Accumulates transforms on the way down and feeds every drawable through a
// TriangleFunctor, which expands strips, fans, quads and indexed sets into triangles.
class TriangleGatherer : public osg::NodeVisitor {
 public:
  TriangleGatherer(camctl::TriangleSoup& soup, osg::Node::NodeMask mask)
      : osg::NodeVisitor(TRAVERSE_ACTIVE_CHILDREN), _soup(soup) {
    setTraversalMask(mask);
    _matrices.push_back(osg::Matrixd::identity());
  }

  void apply(osg::Transform& transform) override {
    // Render-to-texture and HUD cameras draw elsewhere; only nested cameras are scenery.
    if (auto* camera = transform.asCamera();
        camera && camera->getRenderOrder() != osg::Camera::NESTED_RENDER)
      return;
    osg::Matrixd m = _matrices.back();
    transform.computeLocalToWorldMatrix(m, this);
    _matrices.push_back(m);
    traverse(transform);
    _matrices.pop_back();
  }

  void apply(osg::Drawable& drawable) override {
    osg::TriangleFunctor<TriangleSink> functor;
    functor.soup = &_soup;
    functor.toWorld = _matrices.back();
    drawable.accept(functor);
  }

 private:
  camctl::TriangleSoup& _soup;
  std::vector<osg::Matrixd> _matrices;
};

}  // namespace

camctl::TriangleSoup SceneCollision::triangles(const osg::Node& scene,
                                               osg::Node::NodeMask traversalMask) {
  camctl::TriangleSoup soup;
  TriangleGatherer gatherer(soup, traversalMask);
  // The visitor does not modify the graph; accept() is simply not const in OSG.
  const_cast<osg::Node&>(scene).accept(gatherer);
  return soup;
}

SceneCollision::SceneCollision(const osg::Node& scene, osg::Node::NodeMask traversalMask)
    : _scene(std::make_unique<camctl::CollisionScene>(triangles(scene, traversalMask))) {}

}  // namespace osgCamCtl
