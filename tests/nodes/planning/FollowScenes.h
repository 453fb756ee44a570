#pragma once
// The scene of the follow-camera tests: the divided hall of the planning tests
// (tests/core/planning/PlanningScenes.h: a closed 24 x 12 x 4 hall split by a wall at y ≈ 7
// from x = 6 to 18) as OSG geometry, its Bullet scene (osgCamCtl::SceneCollision) and a
// coarse roadmap (camctl::RoadmapBuilder, Δx = 0.5, ~1 s), built once per test binary; an
// avatar (a small box under an osg::MatrixTransform) walked along a polyline; and the
// per-frame checks every test makes.
#include <osg/Geode>
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>

#include <algorithm>
#include <memory>
#include <vector>

#include "../../core/planning/PlanningScenes.h"
#include "TriangleGeode.h"
#include "camctl/planning/RoadmapBuilder.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/SceneCollision.h"

namespace follow_test {

// The simulation step of the tests (30 fps) and the cameras' clearance from the geometry.
constexpr double kFrame = 1.0 / 30.0;
constexpr float kRadius = 0.2f;

struct Hall {
  osg::ref_ptr<osg::Geode> node = camctl_test::geodeOf(camctl::test::dividedHall());
  osg::ref_ptr<osgCamCtl::SceneCollision> collision = new osgCamCtl::SceneCollision(*node);
  // The collision scene is owned by `collision` (kept alive by the Hall singleton).
  std::shared_ptr<const camctl::CollisionScene> scene{std::shared_ptr<void>(), &collision->scene()};
  std::shared_ptr<const camctl::Roadmap> roadmap = std::make_shared<const camctl::Roadmap>(
      camctl::RoadmapBuilder(*scene, camctl::test::coarseSettings()).build());
};

inline Hall& hall() {
  static Hall instance;
  return instance;
}

// A camera of the follow kind (FollowManipulator, SpectatorManipulator: ch. 3 §4.2–4.3) on
// the hall's roadmap and Bullet scene, at most `maxSpeed` fast, `radius` clear of the
// geometry, 3 behind its target and 0.3 rad above it.
template <typename Camera>
osg::ref_ptr<Camera> cameraInHall(double maxSpeed, float radius) {
  osg::ref_ptr<Camera> m = new Camera(hall().roadmap, hall().scene);
  m->setMaxSpeed(maxSpeed);
  m->setCameraRadius(radius);
  m->setFollowDistance(3.0);
  m->setElevation(0.3);
  return m;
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
