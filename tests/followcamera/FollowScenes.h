#pragma once
// The scene of the follow-camera tests: the divided hall of the planning tests
// (tests/planning/PlanningScenes.h: a closed 24 x 12 x 4 hall split by a wall at y ≈ 7
// from x = 6 to 18) as OSG geometry, its Bullet scene (osgCamCtl::SceneCollision) and a
// coarse roadmap (camctl::RoadmapBuilder, Δx = 0.5, ~1 s), built once per test binary; an
// avatar (a small box under an osg::MatrixTransform) walked along a polyline; and the
// per-frame checks every test makes.
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>

#include <algorithm>
#include <memory>
#include <vector>

#include "../planning/PlanningScenes.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/SceneCollision.h"

namespace follow_test {

inline osg::ref_ptr<osg::Geode> geodeOf(const camctl::TriangleSoup& soup) {
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  for (std::size_t i = 0; i < soup.triangleCount(); ++i)
    for (const Eigen::Vector3f& p : soup.triangle(i)) vertices->push_back({p.x(), p.y(), p.z()});
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setVertexArray(vertices.get());
  geometry->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, vertices->size()));
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(geometry.get());
  return geode;
}

struct Hall {
  osg::ref_ptr<osg::Geode> node = geodeOf(camctl::test::dividedHall());
  osg::ref_ptr<osgCamCtl::SceneCollision> collision = new osgCamCtl::SceneCollision(*node);
  // The collision scene is owned by `collision` (kept alive by the Hall singleton).
  std::shared_ptr<const camctl::CollisionScene> scene{std::shared_ptr<void>(), &collision->scene()};
  std::shared_ptr<const camctl::Roadmap> roadmap = [this] {
    camctl::RoadmapSettings s;
    s.cellSize = 0.5f;
    s.minRadius = 0.2f;
    s.maxRadius = 2.0f;
    s.visibilityRays = 32;
    return std::make_shared<const camctl::Roadmap>(camctl::RoadmapBuilder(*scene, s).build());
  }();
};

inline Hall& hall() {
  static Hall instance;
  return instance;
}

// An avatar walking a polyline at constant speed (world position of its box centre).
class Avatar {
 public:
  Avatar(std::vector<osg::Vec3d> route, double speed)
      : _route(std::move(route)), _speed(speed), _transform(new osg::MatrixTransform) {
    osg::ref_ptr<osg::Geode> body = new osg::Geode;
    body->addDrawable(new osg::ShapeDrawable(new osg::Box({0, 0, 0}, 0.4f)));
    _transform->addChild(body.get());
    moveTo(0.0);
  }
  osg::MatrixTransform* node() const { return _transform.get(); }
  double length() const {
    double sum = 0.0;
    for (std::size_t i = 1; i < _route.size(); ++i) sum += (_route[i] - _route[i - 1]).length();
    return sum;
  }
  double duration() const { return length() / _speed; }
  osg::Vec3d at(double time) const {
    double s = std::max(0.0, time) * _speed;
    for (std::size_t i = 1; i < _route.size(); ++i) {
      const double piece = (_route[i] - _route[i - 1]).length();
      if (s <= piece) return _route[i - 1] + (_route[i] - _route[i - 1]) * (s / piece);
      s -= piece;
    }
    return _route.back();
  }
  void moveTo(double time) { _transform->setMatrix(osg::Matrixd::translate(at(time))); }

 private:
  std::vector<osg::Vec3d> _route;
  double _speed;
  osg::ref_ptr<osg::MatrixTransform> _transform;
};

inline Eigen::Vector3f eigen(const osg::Vec3d& v) {
  return osgCamCtl::toEigen(osg::Vec3f(v));
}

// Line of sight from the eye to the avatar's centre.
inline bool sees(const osg::Vec3d& eye, const osg::Vec3d& target) {
  return !hall().scene->anyHit(eigen(eye), eigen(target));
}

inline float clearance(const osg::Vec3d& eye) {
  return hall().scene->distance(eigen(eye));
}

}  // namespace follow_test
